// One tuning value: a text field, a mark beside it while what is typed
// differs from what the robot reports it runs, and its Send button; under
// them the byte that will be sent or why the input is refused, and what the
// robot reports. Refused input sends nothing.
//
// The field starts from the robot's value and follows the robot's reports
// until the user types; a typed value stays (marked) until it is sent and
// the robot reports it, or the user types the robot's value back. In a
// replay the field is read-only and shows the recording's value at the
// replay's clock.
//
// Every line is one line high whatever it says (a text too long for it is
// elided, all of it in its tooltip), so a message that appears or grows
// never moves another control under the pointer.
#ifndef RONNY_WIDGETS_TUNING_FIELD_HPP
#define RONNY_WIDGETS_TUNING_FIELD_HPP

#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QWidget>
#include <functional>
#include <optional>

#include "widgets/elided_label.hpp"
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
    QLabel *robotLabel() const { return robot_; }
    QLabel *differenceMark() const { return mark_; }

    // Sends the current value if it is accepted (the Send button, Return).
    void trySend();

    // What the robot reports it runs (gains as gains), and its line
    // ("robot: 3200", "robot: unknown"); an untouched field takes the value.
    void showRobot(std::optional<int> value, const QString &line);
    // The value typed, as the user means it (not the wire byte); empty
    // when it is no whole number.
    std::optional<int> typedValue() const;
    // What is typed differs from what the robot reports.
    bool differsFromRobot() const;
    // Puts a value into the field as if typed (a gain set loaded).
    void setTypedValue(int value);
    // A replay: read-only, showing the recording's value.
    void setReplay(bool replay);

signals:
    // An accepted value to send: the wire value and the text that produced it.
    void valueAccepted(int wireValue, const QString &text);

private:
    void check();
    void updateMark();

    Parser parser_;
    QLineEdit *edit_;
    QLabel *mark_;
    QPushButton *send_;
    ElidedLabel *message_;
    ElidedLabel *robot_;
    std::optional<int> robotValue_;
    bool following_ = true; // the field shows the robot's value until the user types
    bool replay_ = false;
};

} // namespace ronny::widgets

#endif
