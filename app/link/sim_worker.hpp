// The link-thread side of the in-process simulated robot: it owns a
// Simulation (firmware/sim), advances it in step with the wall clock (or
// faster, for tests) and hands what its Bluetooth link delivers to the
// decoder, exactly as SerialWorker does with a real port.
#ifndef RONNY_LINK_SIM_WORKER_HPP
#define RONNY_LINK_SIM_WORKER_HPP

#include <QElapsedTimer>
#include <QTimer>
#include <memory>
#include <mutex>
#include <string>

#include "link/link_worker.hpp"
#include "sim/maze.hpp"
#include "sim/robot_profile.hpp"
#include "sim/plane.hpp"

namespace ronny::sim {
class Simulation;
}

namespace ronny::link {

class SimWorker : public LinkWorker {
    Q_OBJECT
public:
    // How often simulated time catches up with the wall clock. A slice costs
    // far more in waking the thread than in simulating (the simulator runs
    // well over a thousand times faster than real time), so slices are as
    // long as a user cannot notice: the robot's data comes at 5-25 Hz, and a
    // command written to the robot enters its link within one slice.
    static constexpr int kTickMs = 20;

    // `robot`: the simulated robot's profile (docs/robot-profiles.md).
    SimWorker(const ronny::sim::Maze &maze, QString mazeName, const ronny::sim::RobotProfile &robot = {});
    ~SimWorker() override;

    void start() override;
    void stop() override;
    void write(const QByteArray &frame) override;
    void shutdown() override;

    // The robot's own controls.
    void setAutonomousSwitch(bool autonomous);
    void pressStartButton();
    void resetRobot();
    // Simulated seconds per wall-clock second (1 = real time).
    void setSpeed(double speed);

    // Where the simulated robot really is (world millimetres, as of the last
    // tick): what the station's estimate is measured against. Any thread.
    ronny::sim::Pose truePose() const;
    const ronny::sim::Maze &maze() const { return maze_; }

signals:
    // The control unit's mission state ("search", "return", ...) whenever it
    // changes; `stopped` once the mission has ended.
    void missionStateChanged(const QString &state, bool stopped);

private:
    void tick();
    void restartPacing();
    void reportMissionState();
    void pressPendingStart();
    void notePose();

    ronny::sim::Maze maze_;
    QString mazeName_;
    ronny::sim::RobotProfile robot_;
    std::unique_ptr<ronny::sim::Simulation> simulation_;
    QTimer timer_;
    QElapsedTimer wallClock_;
    int64_t simulatedAtPacingStartNs_ = 0;
    double speed_ = 1.0;
    std::string lastMissionState_;
    bool lastStopped_ = false;
    bool startPending_ = false;
    mutable std::mutex poseMutex_;
    ronny::sim::Pose truePose_;
};

} // namespace ronny::link

#endif
