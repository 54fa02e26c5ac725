// The station's session with the robot, whatever the robot is: the current
// link (a serial port, the in-process simulated robot, a replay of a
// recording), the recording of live links into the session folder, and the
// station's models, which everything crossing the link feeds through one
// path (Link::batchDecoded -> StationModels::apply) in both directions, live
// or replayed alike. No widgets: the window shows what it reports and asks
// it to open, close and send.
#ifndef RONNY_SESSION_SESSION_HPP
#define RONNY_SESSION_SESSION_HPP

#include <QObject>
#include <QString>
#include <QTimer>
#include <memory>

#include "link/link.hpp"
#include "link/session_recorder.hpp"
#include "model/dialect_check.hpp"
#include "model/station_models.hpp"
#include "protocol/ronny_protocol.h"
#include "sim/robot_profile.hpp"

namespace ronny::link {
class ReplayLink;
class SimLink;
} // namespace ronny::link

namespace ronny::session {

class Session : public QObject {
    Q_OBJECT
public:
    // How often the traffic rates are computed.
    static constexpr int kStatsIntervalMs = 1000;
    // How often the link's health and the age of its last byte are updated.
    static constexpr int kHealthIntervalMs = 250;

    explicit Session(QObject *parent = nullptr);
    ~Session() override;

    model::StationModels &models() { return models_; }
    const model::StationModels &models() const { return models_; }
    link::Link *link() const { return link_.get(); }
    // The current link as a replay or as the simulated robot; nothing when
    // it is another kind.
    link::ReplayLink *replay() const;
    link::SimLink *simulation() const;
    // On a serial link: whether its robot speaks the other dialect.
    const model::DialectCheck &dialectCheck() const { return dialectCheck_; }

    // The dialect of the serial links opened from now on.
    void setDialect(ronny_dialect dialect) { dialect_ = dialect; }
    ronny_dialect dialect() const { return dialect_; }
    // Where live sessions are recorded; empty (the default) records nothing.
    void setRecordingDirectory(const QString &directory);
    QString recordingDirectory() const { return recordingDirectory_; }
    // For the recordings of links opened from now on.
    void setRecordingLimits(const link::RecordingLimits &limits) { recordingLimits_ = limits; }
    // The current session's file, once its first bytes were written.
    QString recordingPath() const { return recordingPath_; }
    // The robot profile of the simulated robots opened from now on
    // (docs/robot-profiles.md; the nominal robot by default).
    void setSimulationRobot(const ronny::sim::RobotProfile &robot) { simulationRobot_ = robot; }
    // The maze the simulated robot opens in when none is named.
    void setSimulationMaze(const QString &mazePath) { simulationMaze_ = mazePath; }
    QString simulationMaze() const { return simulationMaze_; }

    // Every opening of a link starts a new session: the link's clock starts
    // at zero and the plot, inspector, robot state and statistics start
    // empty. The map is kept (the default: the robot does not send it again
    // until End) or cleared, as the user chose. A link that comes back by
    // itself after a loss stays in its session and keeps everything.
    void setKeepMapOnNewLink(bool keep) { keepMapOnNewLink_ = keep; }
    bool keepMapOnNewLink() const { return keepMapOnNewLink_; }

    // Opens a serial port (any path, a pseudo-terminal too).
    void openSerial(const QString &path, qint32 baud);
    // Opens the in-process simulated robot in a maze file; false (and
    // openFailed with the reason) when the maze cannot be used.
    bool openSimulation(const QString &mazePath);
    // Replays a session recording through the same models, which start
    // empty; false (and openFailed) when the file cannot be replayed. Opens
    // paused at the start.
    bool openReplay(const QString &path);
    // Makes any link the current one (closing the previous) and opens it.
    void attach(std::unique_ptr<link::Link> link);
    void close();

    // Whether a frame sent now reaches a robot: the link is open and drives one.
    bool canSend() const;
    // Why driving is refused now ("not connected to a robot.", autonomous
    // mode, ...); empty when it is allowed.
    QString driveRefusal() const;
    // Writes a frame to the robot when canSend(); false (and nothing sent)
    // otherwise. What was sent comes back decoded, as Sent events.
    bool send(const QByteArray &frame);
    // Sends the current robot's stop, if its dialect has one (see
    // stopFrame()); false when nothing was sent.
    bool sendStop();
    // The dialect the current link speaks (the simulated robot: standard).
    ronny_dialect linkDialect() const;

signals:
    // The current link changed: a new one attached, or none (closed).
    void linkChanged(ronny::link::Link *link);
    void stateChanged(ronny::link::LinkState state, const QString &text);
    // An open* call failed; `reason` says why in words.
    void openFailed(const QString &reason);
    void recordingDirectoryChanged(const QString &directory);
    void recordingStarted(const QString &path);
    void recordingFailed(const QString &reason);
    // canSend() or driveRefusal() may have changed.
    void sendingPermissionChanged();

private:
    void deliver(const link::DecodedBatch &batch);
    void startRecording(link::Link &link);
    void followHealth(link::LinkState state);
    // Whenever a robot's link opens, asks it for its regulator settings, so
    // the tuning panel shows what it runs.
    void askForRobotSettings(link::LinkState state);

    model::StationModels models_;
    model::DialectCheck dialectCheck_;
    std::unique_ptr<link::Link> link_;
    QTimer statsTimer_;
    QTimer healthTimer_;
    bool linkIsLive_ = false;  // a robot's link, not a replay
    bool linkWasOpen_ = false; // the current link has been open once
    bool keepMapOnNewLink_ = true;
    ronny_dialect dialect_ = RONNY_DIALECT_STANDARD;
    QString recordingDirectory_;
    link::RecordingLimits recordingLimits_;
    QString recordingPath_;
    QString simulationMaze_;
    ronny::sim::RobotProfile simulationRobot_;
};

} // namespace ronny::session

#endif
