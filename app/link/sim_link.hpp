// A Link to the in-process simulated robot: the three units' firmware cores
// in a simulated maze, paced to real time on the link thread. To the rest of
// the station it looks exactly like a serial port.
#ifndef RONNY_LINK_SIM_LINK_HPP
#define RONNY_LINK_SIM_LINK_HPP

#include <memory>

#include "link/sim_worker.hpp"
#include "link/threaded_link.hpp"

namespace ronny::link {

class SimLink : public ThreadedLink {
    Q_OBJECT
public:
    // Reads and checks the maze; nothing and the problems in `error` when it
    // cannot be used. `robot`: the simulated robot (the nominal one by default).
    static std::unique_ptr<SimLink> create(const QString &mazePath, QString *error,
                                           const ronny::sim::RobotProfile &robot = {});

    QString name() const override;
    LinkDescription description() const override;
    QString mazeName() const { return mazeName_; }
    QString missionState() const { return missionState_; }
    bool missionStopped() const { return missionStopped_; }

    void setAutonomousSwitch(bool autonomous);
    void pressStartButton();
    void resetRobot();
    // Simulated seconds per wall-clock second; 1 (real time) by default.
    void setSpeed(double speed);
    // The simulated robot's true pose and its maze (SimWorker::truePose).
    ronny::sim::Pose truePose() const { return simWorker()->truePose(); }
    const ronny::sim::Maze &maze() const { return simWorker()->maze(); }

signals:
    void missionStateChanged(const QString &state, bool stopped);

private:
    SimLink(SimWorker *worker, QString mazeName, QString robotName);
    SimWorker *simWorker() const { return static_cast<SimWorker *>(worker()); }

    QString mazeName_;
    QString robotName_;
    QString missionState_;
    bool missionStopped_ = false;
};

} // namespace ronny::link

#endif
