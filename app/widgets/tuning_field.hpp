// One tuning value: a text field, a line beside it that shows the byte that
// will be sent or why the input is refused, and its Send button. Refused
// input sends nothing.
#ifndef RONNY_WIDGETS_TUNING_FIELD_HPP
#define RONNY_WIDGETS_TUNING_FIELD_HPP

#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QWidget>
#include <functional>

#include "widgets/tuning_input.hpp"

namespace ronny::widgets {

class TuningField : public QWidget {
    Q_OBJECT
public:
    using Parser = std::function<TuningInput(const QString &)>;

    TuningField(Parser parser, const QString &initialText, QWidget *parent = nullptr);

    QLineEdit *edit() const { return edit_; }
    QPushButton *sendButton() const { return send_; }
    QString message() const { return message_->text(); }
    bool isAccepted() const { return parser_(edit_->text()).accepted(); }

    // Sends the current value if it is accepted (the Send button, Return).
    void trySend();

signals:
    // An accepted value to send: the wire value and the text that produced it.
    void valueAccepted(int wireValue, const QString &text);

private:
    void check();

    Parser parser_;
    QLineEdit *edit_;
    QLabel *message_;
    QPushButton *send_;
};

} // namespace ronny::widgets

#endif
