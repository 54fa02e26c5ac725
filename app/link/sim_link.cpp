#include "link/sim_link.hpp"

#include <QCoreApplication>
#include <QFileInfo>

#include "sim/maze_load.hpp"

namespace ronny::link {

std::unique_ptr<SimLink> SimLink::create(const QString &mazePath, QString *error)
{
    std::vector<std::string> problems;
    const auto maze = ronny::sim::loadValidMaze(mazePath.toStdString(), problems);
    if (!maze) {
        QStringList lines;
        for (const std::string &problem : problems) {
            lines << QString::fromStdString(problem);
        }
        if (error) {
            *error = lines.isEmpty() ? QCoreApplication::translate("SimLink", "cannot read %1").arg(mazePath) : lines.join(QLatin1Char('\n'));
        }
        return nullptr;
    }
    const QString name = QFileInfo(mazePath).fileName();
    return std::unique_ptr<SimLink>(new SimLink(new SimWorker(*maze, name), name));
}

SimLink::SimLink(SimWorker *worker, QString mazeName) : ThreadedLink(worker), mazeName_(std::move(mazeName))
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
    return {QStringLiteral("simulator"),
            {{QStringLiteral("maze"), mazeName_}, {QStringLiteral("dialect"), QStringLiteral("standard")}}};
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
