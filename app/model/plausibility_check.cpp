#include "model/plausibility_check.hpp"

#include <QCoreApplication>

#include "model/ir_sensors.hpp"

namespace ronny::model {

QString PlausibilityCheck::suspectReason(const ronny::Message &message) const
{
    switch (ronny::idOf(message)) {
    case RONNY_MSG_SENSOR_RELAY:
        return checkDistances(as<RONNY_MSG_SENSOR_RELAY>(message).mm);
    case RONNY_MSG_SENSOR_READINGS:
        return checkDistances(as<RONNY_MSG_SENSOR_READINGS>(message).mm);
    default:
        return {};
    }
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
            return QCoreApplication::translate("PlausibilityCheck", "%1 %2 mm is outside what the sensor measures (%3-%4 mm)")
                .arg(irSensorName(sensor))
                .arg(value)
                .arg(info.minimumMm)
                .arg(info.maximumMm);
        }
    }
    return {};
}

} // namespace ronny::model
