#include "widgets/keyboard_help_dialog.hpp"

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QKeySequence>
#include <QLabel>
#include <QVBoxLayout>


namespace ronny::widgets {

KeyboardHelpDialog::KeyboardHelpDialog(const QList<TeleopController::KeyBinding> &otherControls, QWidget *parent)
    : QDialog(parent), table_(new QTableWidget(this))
{
    setWindowTitle(tr("Keyboard shortcuts"));
    auto *intro = new QLabel(tr("Driving is armed while the map or the Manual driving pad has the keyboard "
                                "focus (click it, or Tab to it). Anywhere else the keys belong to the "
                                "control under the focus and never drive."),
                             this);
    intro->setWordWrap(true);

    QList<TeleopController::KeyBinding> rows = TeleopController::keyBindings();
    rows.append({QKeySequence(QKeySequence::Open).toString(QKeySequence::NativeText), tr("open a recording")});
    rows.append({QKeySequence(QKeySequence::Quit).toString(QKeySequence::NativeText), tr("quit")});
    rows.append(otherControls);
    table_->setColumnCount(2);
    table_->setRowCount(static_cast<int>(rows.size()));
    table_->setHorizontalHeaderLabels({tr("Keys and buttons"), tr("Action")});
    for (int row = 0; row < rows.size(); ++row) {
        table_->setItem(row, 0, new QTableWidgetItem(rows[row].keys));
        table_->setItem(row, 1, new QTableWidgetItem(rows[row].action));
    }
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setTabKeyNavigation(false);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->resizeColumnToContents(0);

    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(intro);
    layout->addWidget(table_, 1);
    layout->addWidget(buttons);
    resize(560, 420);
}

} // namespace ronny::widgets
