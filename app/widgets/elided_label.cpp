#include "widgets/elided_label.hpp"

#include <QPainter>
#include <QStyle>

namespace ronny::widgets {

ElidedLabel::ElidedLabel(QWidget *parent) : QLabel(parent)
{
    setTextFormat(Qt::PlainText);
    setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Preferred);
}

void ElidedLabel::setText(const QString &text)
{
    if (text != QLabel::text()) {
        QLabel::setText(text);
        updateToolTip();
    }
}

void ElidedLabel::setExplanation(const QString &explanation)
{
    explanation_ = explanation;
    updateToolTip();
}

bool ElidedLabel::isElided() const { return fontMetrics().horizontalAdvance(text()) > contentsRect().width(); }

QSize ElidedLabel::minimumSizeHint() const
{
    const QSize full = QLabel::minimumSizeHint();
    return QSize(std::min(full.width(), fontMetrics().horizontalAdvance(QStringLiteral("Mmmm…"))), full.height());
}

void ElidedLabel::paintEvent(QPaintEvent *)
{
    QPainter painter(this);
    const QRect area = contentsRect();
    const QString shown = fontMetrics().elidedText(text(), Qt::ElideRight, area.width());
    style()->drawItemText(&painter, area, static_cast<int>(alignment()), palette(), isEnabled(), shown,
                          foregroundRole());
}

void ElidedLabel::resizeEvent(QResizeEvent *event)
{
    QLabel::resizeEvent(event);
    updateToolTip();
}

void ElidedLabel::updateToolTip()
{
    if (!isElided()) {
        setToolTip(explanation_);
    } else {
        setToolTip(explanation_.isEmpty() ? text() : text() + QStringLiteral("\n\n") + explanation_);
    }
}

} // namespace ronny::widgets
