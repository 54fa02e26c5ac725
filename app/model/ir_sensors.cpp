#include "model/ir_sensors.hpp"

#include <QCoreApplication>
#include <QLocale>
#include <array>

namespace ronny::model {

namespace {
// Sensors 1-4 are Sharp GP2Y0A21 (71-304 mm), sensor 5 a GP2Y0A02YK (148-891 mm).
const std::array<IrSensorInfo, RONNY_IR_COUNT> kSensors = {{
    {QT_TRANSLATE_NOOP("IrSensors", "left rear"), 71, 304},
    {QT_TRANSLATE_NOOP("IrSensors", "left front"), 71, 304},
    {QT_TRANSLATE_NOOP("IrSensors", "right front"), 71, 304},
    {QT_TRANSLATE_NOOP("IrSensors", "right rear"), 71, 304},
    {QT_TRANSLATE_NOOP("IrSensors", "front"), 148, 891},
}};
const IrSensorInfo kUnknownSensor = {"?", 0, 0};
} // namespace

QString irSensorName(int sensor) { return QCoreApplication::translate("IrSensors", irSensorInfo(sensor).name); }

const IrSensorInfo &irSensorInfo(int sensor)
{
    if (sensor < 0 || sensor >= RONNY_IR_COUNT) {
        return kUnknownSensor;
    }
    return kSensors[static_cast<size_t>(sensor)];
}

IrReading classifyIrReading(uint16_t value)
{
    if (value == RONNY_IR_BELOW_RANGE) {
        return IrReading::BelowRange;
    }
    if (value == RONNY_IR_ABOVE_RANGE) {
        return IrReading::AboveRange;
    }
    return IrReading::InRange;
}

QString formatIrReading(int sensor, uint16_t value)
{
    const IrSensorInfo &info = irSensorInfo(sensor);
    switch (classifyIrReading(value)) {
    case IrReading::BelowRange:
        return QCoreApplication::translate("IrSensors", "below range (< %1 mm)").arg(info.minimumMm);
    case IrReading::AboveRange:
        return QCoreApplication::translate("IrSensors", "above range (> %1 mm)").arg(info.maximumMm);
    case IrReading::InRange:
        break;
    }
    return QCoreApplication::translate("IrSensors", "%1 mm").arg(QLocale().toString(value));
}

} // namespace ronny::model
