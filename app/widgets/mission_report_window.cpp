#include "widgets/mission_report_window.hpp"

#include <QDialogButtonBox>
#include <QDir>
#include <QEvent>
#include <QPixmap>
#include <QVBoxLayout>
#include <algorithm>

namespace ronny::widgets {

MissionReportWindow::MissionReportWindow(QWidget *parent)
    : QDialog(parent), scroll_(new QScrollArea(this)), page_(new QLabel), saved_(new QLabel(this))
{
    setWindowTitle(tr("Mission report"));
    setObjectName(QStringLiteral("mission-report"));
    scroll_->setWidget(page_);
    scroll_->setWidgetResizable(false);
    scroll_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    // Always there, so the page's width does not change with its height.
    scroll_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOn);
    scroll_->viewport()->installEventFilter(this);
    saved_->setWordWrap(true);
    saved_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(scroll_, 1);
    layout->addWidget(saved_);
    layout->addWidget(buttons);
    resize(720, 900);
}

void MissionReportWindow::showReport(const MadeReport &report)
{
    shown_ = report.page;
    QStringList lines;
    for (const QString &file : report.saved)
        lines << tr("Saved: %1").arg(QDir::toNativeSeparators(file));
    if (!report.problem.isEmpty())
        lines << tr("Problem: %1").arg(report.problem);
    saved_->setText(lines.join(u'\n'));
    scalePage();
}

bool MissionReportWindow::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == scroll_->viewport() && event->type() == QEvent::Resize)
        scalePage();
    return QDialog::eventFilter(watched, event);
}

// The page as wide as the scroll area; the paper stays white whatever the
// window's palette, as the page is drawn.
void MissionReportWindow::scalePage()
{
    if (shown_.isNull()) {
        page_->setText(tr("No report could be drawn."));
        page_->adjustSize();
        return;
    }
    const int width = std::max(300, scroll_->viewport()->width() - 2);
    page_->setPixmap(QPixmap::fromImage(shown_.scaledToWidth(width, Qt::SmoothTransformation)));
    page_->adjustSize();
}

} // namespace ronny::widgets
