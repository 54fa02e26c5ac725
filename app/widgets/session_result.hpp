// The result column of the session list: how a session went, read from the
// whole recording once (record by record, on a thread of its own): manual
// driving or an autonomous run from its start button, the mission's
// outcome and score where the robot's messages tell them, the regulator
// settings in force (the last the robot reported) and the regulator's
// wall-following score (runscore). Results are kept for the window's
// lifetime per file, its size and its time of change, so a file is read
// again only when it changed.
#ifndef RONNY_WIDGETS_SESSION_RESULT_HPP
#define RONNY_WIDGETS_SESSION_RESULT_HPP

#include <QDateTime>
#include <QHash>
#include <QObject>
#include <QString>
#include <QStringList>
#include <optional>

#include "mission/mission_tracker.hpp"
#include "runscore/error_statistics.hpp"
#include "runscore/regulator_gains.hpp"

namespace ronny::widgets {

struct SessionResult {
    enum class Driving { None, Manual, Autonomous };
    Driving driving = Driving::None;
    std::optional<double> startS;  // the start button, seconds into the session
    // The session's last mission (ronny::mission, as `ronny report` reads
    // it): its result, and its competition score once it ended in one.
    std::optional<mission::MissionResult> mission;
    std::optional<mission::Phase> abortedAs;
    std::optional<double> scoreS;
    std::optional<runscore::RegulatorGains> gains; // in force at the end
    runscore::ErrorStatistics wallError;
    QString problem; // why the file could not be read (to its end)

    // "completed 123.4 s, KP 3200, KD 4640, trim 4, RMS 11.5 mm", "aborted:
    // collision", "manual", "no robot messages".
    QString text() const;
    // The whole story, for the tooltip.
    QString explanation() const;
};

// Reads a whole recording (any thread).
SessionResult readSessionResult(const QString &path);

// The results of the listed files, read one at a time in the background.
class SessionResults : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;

    // Asks for the result of a file as it is now; resultReady follows (at
    // once when it is known already).
    void request(const QString &path);
    // Drops the requests not read yet (a new listing follows).
    void clearQueue() { queue_.clear(); }

signals:
    void resultReady(const QString &path, const ronny::widgets::SessionResult &result);

private:
    struct Known {
        qint64 size = 0;
        QDateTime modified;
        SessionResult result;
    };
    void readNext();

    QHash<QString, Known> known_;
    QStringList queue_;
    bool reading_ = false;
};

} // namespace ronny::widgets

#endif
