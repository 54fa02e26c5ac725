#include "widgets/about_dialog.hpp"

#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QPushButton>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

#include "protocol/ronny_protocol.h"
#include "version/ronny_version.h"

namespace ronny::widgets {
namespace {

QString hex(uint8_t byte) { return QStringLiteral("0x%1").arg(byte, 2, 16, QLatin1Char('0')); }

// "standard, 2015", "standard" or "2015": which dialects decode this entry.
QString dialectsOf(ronny_msg_id id, uint8_t header)
{
    QStringList dialects;
    if (ronny_lookup(RONNY_DIALECT_STANDARD, header) == id)
        dialects << QStringLiteral("standard");
    if (ronny_lookup(RONNY_DIALECT_2015, header) == id)
        dialects << QStringLiteral("2015");
    return dialects.join(QStringLiteral(", "));
}

QStringList rowOf(int index)
{
    const auto id = static_cast<ronny_msg_id>(index);
    const ronny_message_info *info = ronny_info(id);
    return {hex(info->header), QString::fromLatin1(ronny_message_name(id)),
            QStringLiteral("%1 → %2").arg(QString::fromLatin1(ronny_module_name(info->from)),
                                          QString::fromLatin1(ronny_module_name(info->to))),
            QString::number(info->length), dialectsOf(id, info->header)};
}

QTableWidget *protocolTable(QWidget *parent)
{
    auto *table = new QTableWidget(RONNY_MSG_COUNT, 5, parent);
    table->setHorizontalHeaderLabels({QCoreApplication::translate("AboutDialog", "Header"), QCoreApplication::translate("AboutDialog", "Message"), QCoreApplication::translate("AboutDialog", "From → to"),
                                      QCoreApplication::translate("AboutDialog", "Bytes"), QCoreApplication::translate("AboutDialog", "Dialects")});
    for (int row = 0; row < RONNY_MSG_COUNT; ++row) {
        const QStringList cells = rowOf(row);
        for (int column = 0; column < cells.size(); ++column)
            table->setItem(row, column, new QTableWidgetItem(cells[column]));
    }
    table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table->verticalHeader()->hide();
    table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    return table;
}

} // namespace

AboutDialog::AboutDialog(QWidget *parent) : QDialog(parent)
{
    setWindowTitle(tr("About Ronny Ground Station"));
    auto *layout = new QVBoxLayout(this);
    auto *label = new QLabel(summaryText(), this);
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(label);
    layout->addWidget(new QLabel(tr("Protocol table built into this program:"), this));
    layout->addWidget(protocolTable(this));
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    buttons->button(QDialogButtonBox::Close)->setText(tr("Close")); // Qt's own translations may be missing
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
    resize(560, 620);
}

QString AboutDialog::summaryText() const
{
    return tr("Ronny Ground Station %1\n"
              "The ground station of the Ronny rescue robot.\n"
              "Qt %2 (built with Qt %3)\n"
              "Protocol table: %4 messages")
        .arg(QStringLiteral(RONNY_VERSION), QString::fromLatin1(qVersion()),
             QStringLiteral(QT_VERSION_STR))
        .arg(RONNY_MSG_COUNT);
}

QStringList AboutDialog::protocolTableRows()
{
    QStringList rows;
    for (int row = 0; row < RONNY_MSG_COUNT; ++row)
        rows << rowOf(row).join(QStringLiteral(" | "));
    return rows;
}

} // namespace ronny::widgets
