#include "link/sim_link.hpp"

#include <QFileInfo>

#include "sim/maze_load.hpp"

namespace ronny::link {

std::unique_ptr<SimLink> SimLink::create(const QString &mazePath, QString *error, const ronny::sim::RobotProfile &robot)
{
    std::vector<std::string> problems;
    const auto maze = ronny::sim::loadValidMaze(mazePath.toStdString(), problems);
    if (!maze) {
        QStringList lines;
        for (const std::string &problem : problems) {
            lines << QString::fromStdString(problem);
        }
        if (error) {
            *error = lines.isEmpty() ? QObject::tr("cannot read %1").arg(mazePath) : lines.join(QLatin1Char('\n'));
        }
        return nullptr;
    }
    const QString name = QFileInfo(mazePath).fileName();
    return std::unique_ptr<SimLink>(
        new SimLink(new SimWorker(*maze, name, robot), name, QString::fromStdString(robot.name)));
}

SimLink::SimLink(SimWorker *worker, QString mazeName, QString robotName)
    : ThreadedLink(worker), mazeName_(std::move(mazeName)), robotName_(std::move(robotName))
{
    connect(worker, &SimWorker::missionStateChanged, this, [this](const QString &state, bool stopped) {
        missionState_ = state;
        missionStopped_ = stopped;
        emit missionStateChanged(state, stopped);
    });
}

QString SimLink::name() const { return tr("simulated robot in %1").arg(mazeName_); }

LinkDescription SimLink::description() const
{
    LinkDescription described{QStringLiteral("simulator"),
                              {{QStringLiteral("maze"), mazeName_}, {QStringLiteral("dialect"), QStringLiteral("standard")}}};
    // The robot profile only when it is not the nominal robot: the
    // recordings of the default simulator stay as they were.
    if (robotName_ != QStringLiteral("nominal")) {
        described.settings.append({QStringLiteral("robot"), robotName_});
    }
    return described;
}

void SimLink::setAutonomousSwitch(bool autonomous)
{
    onLinkThread([worker = simWorker(), autonomous] { worker->setAutonomousSwitch(autonomous); });
}

void SimLink::pressStartButton()
{
    onLinkThread([worker = simWorker()] { worker->pressStartButton(); });
}

void SimLink::resetRobot()
{
    onLinkThread([worker = simWorker()] { worker->resetRobot(); });
}

void SimLink::setSpeed(double speed)
{
    onLinkThread([worker = simWorker(), speed] { worker->setSpeed(speed); });
}

} // namespace ronny::link
