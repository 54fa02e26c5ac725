#include "model/plausibility_check.hpp"

#include <QCoreApplication>
#include <cmath>
#include <cstdlib>

#include "model/ir_sensors.hpp"

namespace ronny::model {

namespace {
QString tr(const char *text) { return QCoreApplication::translate("PlausibilityCheck", text); }
} // namespace

QString PlausibilityCheck::suspectReason(const ronny::Message &message, double seconds)
{
    switch (ronny::idOf(message)) {
    case RONNY_MSG_SENSOR_RELAY:
        return checkDistances(as<RONNY_MSG_SENSOR_RELAY>(message).mm);
    case RONNY_MSG_SENSOR_READINGS:
        return checkDistances(as<RONNY_MSG_SENSOR_READINGS>(message).mm);
    case RONNY_MSG_POSITION: {
        const auto &position = as<RONNY_MSG_POSITION>(message);
        return checkPosition(QPoint(position.x, position.y), seconds);
    }
    case RONNY_MSG_AUTONOMOUS_MODE:
    case RONNY_MSG_MANUAL_MODE:
        // The control unit reports its mode when it starts: a robot reset
        // (or carried back to the start) may be anywhere next.
        reset();
        return {};
    default:
        return {};
    }
}

void PlausibilityCheck::reset()
{
    lastPosition_.reset();
}

QString PlausibilityCheck::checkDistances(const std::array<uint16_t, RONNY_IR_COUNT> &mm) const
{
    for (int sensor = 0; sensor < RONNY_IR_COUNT; ++sensor) {
        const uint16_t value = mm[static_cast<size_t>(sensor)];
        if (classifyIrReading(value) != IrReading::InRange) {
            continue;
        }
        const IrSensorInfo &info = irSensorInfo(sensor);
        if (value < info.minimumMm || value > info.maximumMm) {
            return tr("%1 %2 mm is outside what the sensor measures (%3-%4 mm)")
                .arg(QString::fromLatin1(info.name))
                .arg(value)
                .arg(info.minimumMm)
                .arg(info.maximumMm);
        }
    }
    return {};
}

QString PlausibilityCheck::checkPosition(QPoint cell, double seconds)
{
    if (lastPosition_) {
        const int squares = std::max(std::abs(cell.x() - lastPosition_->x()), std::abs(cell.y() - lastPosition_->y()));
        const double reachable = 1 + std::ceil(std::max(0.0, seconds - lastPositionSeconds_) * kMaxSquaresPerSecond);
        if (squares > reachable) {
            return tr("%1 squares from the last position in %2 s")
                .arg(squares)
                .arg(seconds - lastPositionSeconds_, 0, 'f', 1);
        }
    }
    lastPosition_ = cell;
    lastPositionSeconds_ = seconds;
    return {};
}

} // namespace ronny::model
