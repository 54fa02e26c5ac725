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
    out << "heading=" << headingName(map.heading()) << "\npath=";
    for (const QPoint &point : map.path()) {
        out << point.x() << ',' << point.y() << ' ';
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
