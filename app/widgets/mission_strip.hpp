// The mission at a glance, always in view: the phase in words ("inferred"
// beside a phase the station worked out itself), the mission clock, the
// score as the competition's rules count it (while the mission runs: the
// score if it ended now), the link, mapping and rescue time, the squares
// explored of the maze's drivable ones, whether the goal was found and
// whether the supplies were delivered.
//
// The fields flow into as many columns as the width allows (one row on a
// wide screen, three on a laptop's narrow column); every value keeps room
// for its longest text, so nothing is ever cut or elided and the strip does
// not jump as the figures change.
#ifndef RONNY_WIDGETS_MISSION_STRIP_HPP
#define RONNY_WIDGETS_MISSION_STRIP_HPP

#include <QLabel>
#include <QWidget>
#include <array>

#include "mission/mission_tracker.hpp"
#include "model/link_health.hpp"

namespace ronny::widgets {

class MissionStrip : public QWidget {
    Q_OBJECT
public:
    enum class Field { Phase, Clock, Score, Link, Mapping, Rescue, Squares, Goal, Supplies };
    static constexpr int kFieldCount = 9;

    explicit MissionStrip(QWidget *parent = nullptr);

    void showStatus(const mission::MissionStatus &status);
    // The link to the robot: "live", "quiet", "lost", "no link", or
    // "replay" while a recording plays.
    void showLink(model::Health health, bool replay);

    QString valueText(Field field) const { return fields_[index(field)].value->text(); }
    QLabel *valueLabel(Field field) const { return fields_[index(field)].value; }
    QLabel *captionLabel(Field field) const { return fields_[index(field)].caption; }

    bool hasHeightForWidth() const override { return true; }
    int heightForWidth(int width) const override;
    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

protected:
    void resizeEvent(QResizeEvent *event) override;
    void changeEvent(QEvent *event) override;

private:
    struct Slot {
        QLabel *caption = nullptr;
        QLabel *value = nullptr;
        QString widestValue; // the longest text the value can show
    };
    static std::size_t index(Field field) { return static_cast<std::size_t>(field); }
    void addField(Field field, const QString &caption, const QString &widestValue, const QString &tip);
    int fieldWidth(const Slot &slot) const;
    // Places the fields in rows of `width` (when `apply`); returns the height.
    int flow(int width, bool apply) const;

    std::array<Slot, kFieldCount> fields_;
};

} // namespace ronny::widgets

#endif
