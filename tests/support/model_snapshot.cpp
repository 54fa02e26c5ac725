#include "tests/support/model_snapshot.hpp"

#include <sstream>

#include "protocol/ronny_message_json.hpp"

namespace ronny::test {

using namespace ronny::model;

namespace {
void putPoint(std::ostringstream &out, const char *name, const std::optional<QPoint> &point)
{
    out << name << '=';
    if (point) {
        out << point->x() << ',' << point->y();
    } else {
        out << "none";
    }
    out << '\n';
}
} // namespace

std::string snapshotOf(const StationModels &models)
{
    std::ostringstream out;
    const MapModel &map = models.map();
    for (int y = 0; y < MapModel::kSize; ++y) {
        for (int x = 0; x < MapModel::kSize; ++x) {
            out << static_cast<int>(map.cell(QPoint(x, y)));
        }
        out << '\n';
    }
    putPoint(out, "goal", map.goal());
    putPoint(out, "robot", map.robot());
    if (const auto &pose = map.pose()) {
        out << "pose=" << pose->xMm << ',' << pose->yMm << ',' << pose->headingDeg.value_or(-1) << ' '
            << ronny::pose::poseSourceName(pose->positionSource) << '\n';
    }
    out << "path=";
    const auto &path = map.path();
    for (std::size_t run = 0; run < path.runCount(); ++run) {
        for (std::size_t i = path.runBegin(run); i < path.runEnd(run); ++i) {
            out << path.points()[i].xMm << ',' << path.points()[i].yMm << ' ';
        }
        out << "| ";
    }
    const RobotState &robot = models.robot();
    out << "\nmode=" << robotModeName(robot.mode()) << "\ndistances=";
    if (const auto distances = robot.distances()) {
        for (uint16_t mm : *distances) {
            out << mm << ' ';
        }
    }
    out << "\ndriven=" << robot.totalDistanceMm() << " rotated=" << robot.totalRotationDeg()
        << " tape=" << robot.tapeFoundCount() << " reference=" << robot.tapeReference().value_or(-1) << '\n';
    return out.str();
}

std::vector<std::string> jsonLinesOf(const std::vector<ronny::Event> &events)
{
    std::vector<std::string> lines;
    lines.reserve(events.size());
    for (const ronny::Event &event : events) {
        lines.push_back(ronny::toJson(event).dump());
    }
    return lines;
}

} // namespace ronny::test
