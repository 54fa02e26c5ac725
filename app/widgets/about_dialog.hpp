// Help > About: the station's version, the Qt it runs on and was built with,
// and the protocol table compiled into it (from app/protocol/ronny_message_table.h).
#ifndef RONNY_WIDGETS_ABOUT_DIALOG_HPP
#define RONNY_WIDGETS_ABOUT_DIALOG_HPP

#include <QDialog>

namespace ronny::widgets {

class AboutDialog : public QDialog {
    Q_OBJECT
public:
    explicit AboutDialog(QWidget *parent = nullptr);

    // The text shown, for tests and for copying into a bug report.
    QString summaryText() const;
    // One row per table entry: header, name, from -> to, frame length, dialects.
    static QStringList protocolTableRows();
};

} // namespace ronny::widgets

#endif
