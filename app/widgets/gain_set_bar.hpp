// The gain sets of the tuning panel (gain_set.hpp): a list of the saved
// sets (files that are refused listed greyed, with the reason), Load (the
// set's values into the fields, to look at or change before sending), Send
// set (all three to the robot, then one read-back check that the robot
// runs the three), and Save (the robot's current values under a name).
// A status line of reserved height says what happened.
#ifndef RONNY_WIDGETS_GAIN_SET_BAR_HPP
#define RONNY_WIDGETS_GAIN_SET_BAR_HPP

#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QWidget>
#include <optional>

#include "widgets/gain_set.hpp"

namespace ronny::widgets {

class GainSetBar : public QWidget {
    Q_OBJECT
public:
    explicit GainSetBar(QWidget *parent = nullptr);

    // Lists the sets of the folder (gain-sets/ of the data folder).
    void setFolder(const QString &directory);
    QString folder() const { return folder_.directory(); }
    // Reads the folder again.
    void refresh();
    // The robot's values that Save keeps (nothing: not reported yet).
    void setRobotValues(std::optional<GainSet> robot);
    // Whether Send set can reach a robot.
    void setSendingEnabled(bool enabled);
    // What the status line says (the check's outcome, a save, a refusal).
    void setStatus(const QString &text, bool problem = false);
    QString status() const { return status_->text(); }

    QComboBox *sets() const { return sets_; }
    QLineEdit *nameEdit() const { return name_; }
    QPushButton *loadButton() const { return load_; }
    QPushButton *sendButton() const { return send_; }
    QPushButton *saveButton() const { return save_; }
    // The files listed, refused ones too.
    const QList<GainSetFile> &files() const { return files_; }
    // The set chosen in the list; nothing for a refused file.
    std::optional<GainSet> chosen() const;
    // Chooses the set of this name.
    bool choose(const QString &name);

signals:
    void loadRequested(const ronny::widgets::GainSet &set);
    void sendRequested(const ronny::widgets::GainSet &set);

private:
    void save();
    void updateButtons();

    GainSetFolder folder_;
    QList<GainSetFile> files_;
    std::optional<GainSet> robot_;
    bool sending_ = false;
    QComboBox *sets_;
    QPushButton *load_;
    QPushButton *send_;
    QLineEdit *name_;
    QPushButton *save_;
    QLabel *status_;
};

} // namespace ronny::widgets

#endif
