// The robot's regulator settings as the station knows them: what the control
// unit last reported (0x36, after every change and on request), what the
// station sent since (0xC7/0xC8/0xC9, "sent, not yet confirmed" until the
// next report), and a log of both with their session times.
//
// It is rebuilt from the events that crossed the link, both directions, so
// a replay of a session recording shows the same log: the recording keeps
// the frames sent and the reports, and needs nothing else.
#ifndef RONNY_MODEL_REGULATOR_TUNING_HPP
#define RONNY_MODEL_REGULATOR_TUNING_HPP

#include <QObject>
#include <QString>
#include <QStringList>
#include <array>
#include <optional>

#include "recording/timed_event.hpp"

namespace ronny::model {

enum class TuningValue { Kp, Kd, Trim };

class RegulatorTuning : public QObject {
    Q_OBJECT
public:
    static constexpr int kValueCount = 3;
    // The oldest entries go first beyond this many.
    static constexpr int kMaxLogEntries = 500;

    struct Sent {
        int value;     // KP/KD as gains (byte x 32), trim as itself
        double seconds;
    };

    explicit RegulatorTuning(QObject *parent = nullptr);

    // The value the robot reported last (gains as gains), empty before any report.
    std::optional<int> reported(TuningValue value) const;
    // The value sent last, if any.
    std::optional<Sent> lastSent(TuningValue value) const;
    // Sent after the last report: the robot has not confirmed it yet.
    bool awaitingConfirmation(TuningValue value) const;
    // "3200", "3232 (sent, not yet confirmed; robot reported 3200)",
    // "unknown (last sent 3232 at 12.3 s)", "unknown".
    QString describe(TuningValue value) const;
    // "12.300 s sent KP 3232", "12.350 s robot reports KP 3232, KD 4640, trim 0".
    const QStringList &log() const { return log_; }
    // Entries logged since the last clear(), those gone from log() too: a
    // view appends only what is new (rebuilding a long log on every report
    // is what a flood of reports would make expensive).
    qint64 loggedCount() const { return logged_; }

    // Takes the tuning messages of either direction from a batch.
    void apply(const std::vector<recording::TimedEvent> &events);
    void clear();

signals:
    void changed();

private:
    struct Known {
        std::optional<int> reported;
        std::optional<Sent> sent;
        bool awaiting = false;
    };
    void noteSent(TuningValue value, int sent, double seconds);
    void noteReport(int kp, int kd, int trim, double seconds);
    void addLog(double seconds, const QString &text);
    const Known &known(TuningValue value) const { return known_[static_cast<std::size_t>(value)]; }
    Known &known(TuningValue value) { return known_[static_cast<std::size_t>(value)]; }

    std::array<Known, kValueCount> known_{};
    QStringList log_;
    qint64 logged_ = 0;
};

} // namespace ronny::model

#endif
