#include "session/session.hpp"

#include <QElapsedTimer>

#include "link/replay_link.hpp"
#include "link/serial_link.hpp"
#include "link/session_recorder.hpp"
#include "link/sim_link.hpp"
#include "link/threaded_link.hpp"
#include "session/command_frames.hpp"
#include "version/ronny_version.h"

namespace ronny::session {

namespace {
qint64 nowMs()
{
    static QElapsedTimer clock = [] {
        QElapsedTimer timer;
        timer.start();
        return timer;
    }();
    return clock.elapsed();
}
} // namespace

Session::Session(QObject *parent) : QObject(parent), dialectCheck_(this), statsTimer_(this), healthTimer_(this)
{
    connect(&healthTimer_, &QTimer::timeout, this, [this] { models_.health().tick(nowMs()); });
    statsTimer_.start(kStatsIntervalMs);
    connect(&statsTimer_, &QTimer::timeout, this, [this] { models_.stats().sample(nowMs()); });
    models_.stats().sample(nowMs());
    connect(&models_.robot(), &model::RobotState::modeChanged, this, &Session::sendingPermissionChanged);
}

Session::~Session()
{
    // The link's last signals must not reach a half-destroyed session.
    if (link_) {
        link_->disconnect(this);
    }
    link_.reset();
}

link::ReplayLink *Session::replay() const { return qobject_cast<link::ReplayLink *>(link_.get()); }

link::SimLink *Session::simulation() const { return qobject_cast<link::SimLink *>(link_.get()); }

void Session::setRecordingDirectory(const QString &directory)
{
    recordingDirectory_ = directory;
    emit recordingDirectoryChanged(directory);
}

void Session::openSerial(const QString &path, qint32 baud)
{
    attach(std::make_unique<link::SerialLink>(path, baud, dialect_));
}

bool Session::openSimulation(const QString &mazePath)
{
    simulationMaze_ = mazePath;
    QString error;
    std::unique_ptr<link::SimLink> sim = link::SimLink::create(mazePath, &error, simulationRobot_);
    if (!sim) {
        emit openFailed(tr("Could not start the simulated robot: %1").arg(error));
        return false;
    }
    attach(std::move(sim));
    return true;
}

bool Session::openReplay(const QString &path)
{
    QString error;
    std::unique_ptr<link::ReplayLink> replay = link::ReplayLink::create(path, &error);
    if (!replay) {
        emit openFailed(error);
        return false;
    }
    connect(replay.get(), &link::ReplayLink::rewound, this, [this] { models_.clear(); });
    attach(std::move(replay));
    return true;
}

void Session::attach(std::unique_ptr<link::Link> link)
{
    close();
    link_ = std::move(link);
    const link::ReplayLink *replay = qobject_cast<link::ReplayLink *>(link_.get());
    linkIsLive_ = replay == nullptr;
    // Only bytes that crossed a wire can have been damaged on the way.
    const bool serial = qobject_cast<link::SerialLink *>(link_.get()) != nullptr;
    models_.setPlausibilityChecked(serial || (replay && replay->header().crossedAWire()));
    // Only a serial port's robot can speak another dialect than chosen.
    dialectCheck_.start(serial ? std::optional<ronny_dialect>(dialect_) : std::nullopt);
    linkWasOpen_ = false;
    // A replay shows the recorded session alone, map included.
    models_.startSession(linkIsLive_ && keepMapOnNewLink_);
    if (const link::SimLink *sim = simulation())
        models_.mission().setSquaresDrivable(sim->maze().explorableSquares());
    connect(link_.get(), &link::Link::batchDecoded, this, &Session::deliver);
    connect(link_.get(), &link::Link::bytesWritten, this, [this](qint64 bytes) { models_.stats().addBytesOut(bytes); });
    connect(link_.get(), &link::Link::stateChanged, this, [this](link::LinkState state, const QString &text) {
        emit stateChanged(state, text);
        followHealth(state);
        askForRobotSettings(state);
        emit sendingPermissionChanged();
    });
    startRecording(*link_);
    emit linkChanged(link_.get());
    link_->open();
}

void Session::close()
{
    if (!link_) {
        return;
    }
    link_->disconnect(this);
    link_.reset();
    recordingPath_.clear();
    healthTimer_.stop();
    models_.health().linkClosed();
    emit linkChanged(nullptr);
    emit stateChanged(link::LinkState::Closed, tr("Not connected."));
    emit sendingPermissionChanged();
}

void Session::askForRobotSettings(link::LinkState state)
{
    // The 2015 control unit knows neither 0xCA nor 0xCC: its settings stay
    // unknown and its phase is inferred (docs/mission.md).
    const bool standardRobot = simulation() || dialect_ == RONNY_DIALECT_STANDARD;
    if (state == link::LinkState::Open && linkIsLive_ && standardRobot) {
        send(robotStateRequestFrames());
    }
}

void Session::followHealth(link::LinkState state)
{
    if (!linkIsLive_) {
        return;
    }
    model::LinkHealth &health = models_.health();
    switch (state) {
    case link::LinkState::Open:
        if (linkWasOpen_) {
            health.linkReturned(nowMs());
        } else {
            health.linkOpened(nowMs());
        }
        linkWasOpen_ = true;
        healthTimer_.start(kHealthIntervalMs);
        break;
    case link::LinkState::Lost:
    case link::LinkState::Failed:
        health.linkLost(nowMs());
        models_.mission().noteLinkLost(tr("link lost"));
        healthTimer_.start(kHealthIntervalMs);
        break;
    case link::LinkState::Closed:
        health.linkClosed();
        healthTimer_.stop();
        break;
    case link::LinkState::Opening:
        break;
    }
}

void Session::deliver(const link::DecodedBatch &batch)
{
    if (linkIsLive_ && batch.receivedBytes > 0) {
        models_.health().bytesArrived(nowMs());
    }
    models_.stats().addBytesIn(batch.receivedBytes);
    models_.stats().addDroppedEvents(batch.droppedEvents);
    dialectCheck_.add(batch.events);
    models_.apply(batch.events);
}

void Session::startRecording(link::Link &link)
{
    recordingPath_.clear();
    auto *threaded = qobject_cast<link::ThreadedLink *>(&link);
    const link::LinkDescription description = link.description();
    if (recordingDirectory_.isEmpty() || !threaded || description.kind.isEmpty()) {
        return;
    }
    auto recorder = std::make_unique<link::SessionRecorder>(recordingDirectory_, description, QStringLiteral(RONNY_VERSION),
                                                       recordingLimits_);
    connect(recorder.get(), &link::SessionRecorder::recordingStarted, this, [this](const QString &path) {
        recordingPath_ = path;
        emit recordingStarted(path);
    });
    connect(recorder.get(), &link::SessionRecorder::recordingFailed, this, &Session::recordingFailed);
    threaded->recordInto(std::move(recorder));
}

bool Session::canSend() const
{
    return link_ && link_->state() == link::LinkState::Open && link_->acceptsCommands();
}

QString Session::driveRefusal() const
{
    if (!link_ || !link_->acceptsCommands()) {
        return link_ ? tr("this link does not send to a robot.") : tr("not connected to a robot.");
    }
    if (link_->state() != link::LinkState::Open) {
        return tr("the link is not open.");
    }
    if (models_.robot().mode() == model::RobotMode::Autonomous) {
        return tr("the robot reports autonomous mode; set its switch to manual to drive.");
    }
    return {};
}

bool Session::send(const QByteArray &frame)
{
    if (!canSend()) {
        return false;
    }
    link_->write(frame);
    return true;
}

bool Session::sendStop()
{
    const auto frame = stopFrame(linkDialect());
    return frame && send(*frame);
}

ronny_dialect Session::linkDialect() const
{
    if (auto *serial = qobject_cast<link::SerialLink *>(link_.get())) {
        return serial->dialect();
    }
    return RONNY_DIALECT_STANDARD;
}

} // namespace ronny::session
