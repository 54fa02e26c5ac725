#include "link/sim_worker.hpp"

#include <algorithm>

#include "sim/mission_run.hpp"
#include "sim/simulation.hpp"

namespace ronny::link {

namespace {
// A tick never simulates more than this much (times the speed) at once: if
// the host falls behind (a debugger, a suspended laptop) the simulated clock
// slips instead of the GUI thread drowning in a burst of catch-up data.
constexpr int64_t kLongestStepNs = 250 * ronny::sim::kMillisecond;
} // namespace

SimWorker::SimWorker(const ronny::sim::Maze &maze, QString mazeName, const ronny::sim::RobotProfile &robot)
    : LinkWorker(RONNY_DIALECT_STANDARD), maze_(maze), mazeName_(std::move(mazeName)), robot_(robot), timer_(this)
{
    timer_.setTimerType(Qt::PreciseTimer);
    timer_.setInterval(kTickMs);
    connect(&timer_, &QTimer::timeout, this, &SimWorker::tick);
}

SimWorker::~SimWorker() = default;

void SimWorker::start()
{
    if (!simulation_) {
        try {
            ronny::sim::SimulationOptions options;
            options.world.robot = robot_;
            simulation_ = std::make_unique<ronny::sim::Simulation>(maze_, options);
        } catch (const std::exception &error) {
            emit stateChanged(LinkState::Failed,
                              tr("The simulated robot could not start: %1").arg(QString::fromUtf8(error.what())));
            return;
        }
    }
    restartPacing();
    notePose();
    timer_.start();
    emit stateChanged(LinkState::Open, tr("Simulated robot running in maze %1.").arg(mazeName_));
    reportMissionState();
}

void SimWorker::stop()
{
    timer_.stop();
    endOfStream();
    emit stateChanged(LinkState::Closed, tr("Simulated robot stopped."));
}

void SimWorker::shutdown()
{
    timer_.stop();
    simulation_.reset();
}

void SimWorker::write(const QByteArray &frame)
{
    if (!simulation_ || !timer_.isActive() || frame.isEmpty()) {
        return;
    }
    simulation_->pcWrite(reinterpret_cast<const uint8_t *>(frame.constData()), static_cast<size_t>(frame.size()));
    noteSent(frame);
}

void SimWorker::setAutonomousSwitch(bool autonomous)
{
    if (simulation_) {
        simulation_->setMode(autonomous ? ronny::sim::RobotMode::Autonomous : ronny::sim::RobotMode::Manual);
    }
}

void SimWorker::pressStartButton()
{
    if (!simulation_) {
        return;
    }
    // The robot's units need their first second after power-on (sensor
    // samples, bus set-up) before a mission can start; a press that early is
    // held until then, as `ronny mission` does.
    if (simulation_->now() < ronny::sim::kMissionStartDelay) {
        startPending_ = true;
        return;
    }
    simulation_->pressStart();
}

void SimWorker::pressPendingStart()
{
    if (startPending_ && simulation_->now() >= ronny::sim::kMissionStartDelay) {
        startPending_ = false;
        simulation_->pressStart();
    }
}

void SimWorker::resetRobot()
{
    if (!simulation_) {
        return;
    }
    simulation_->reset();
    startPending_ = false;
    endOfStream();
    restartPacing();
    notePose();
    reportMissionState();
}

ronny::sim::Pose SimWorker::truePose() const
{
    const std::lock_guard<std::mutex> lock(poseMutex_);
    return truePose_;
}

void SimWorker::notePose()
{
    const std::lock_guard<std::mutex> lock(poseMutex_);
    truePose_ = simulation_->world().pose();
}

void SimWorker::setSpeed(double speed)
{
    speed_ = std::clamp(speed, 0.01, 10000.0);
    restartPacing();
}

void SimWorker::restartPacing()
{
    simulatedAtPacingStartNs_ = simulation_ ? simulation_->now() : 0;
    wallClock_.start();
}

void SimWorker::tick()
{
    const int64_t target =
        simulatedAtPacingStartNs_ + static_cast<int64_t>(static_cast<double>(wallClock_.nsecsElapsed()) * speed_);
    const int64_t now = simulation_->now();
    if (target <= now) {
        return;
    }
    pressPendingStart();
    const int64_t longest = static_cast<int64_t>(static_cast<double>(kLongestStepNs) * std::max(1.0, speed_));
    const int64_t until = std::min(target, now + longest);
    simulation_->runUntil(until);
    notePose();
    if (until < target) {
        restartPacing(); // the slip: carry on from here in step with the clock
    }
    const std::vector<uint8_t> bytes = simulation_->pcRead();
    deliver(QByteArray(reinterpret_cast<const char *>(bytes.data()), static_cast<qsizetype>(bytes.size())));
    reportMissionState();
}

void SimWorker::reportMissionState()
{
    if (!simulation_) {
        return;
    }
    // Asked after every slice: compared as plain bytes, turned into a
    // QString only when it changed.
    const char *state = simulation_->missionStateName();
    const bool stopped = simulation_->missionStopped();
    if (lastMissionState_ != state || stopped != lastStopped_) {
        lastMissionState_ = state;
        lastStopped_ = stopped;
        emit missionStateChanged(QString::fromLatin1(state), stopped);
    }
}

} // namespace ronny::link
