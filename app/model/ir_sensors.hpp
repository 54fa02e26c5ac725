// The five IR distance sensors as the user sees them: names, measuring ranges
// (2015 system section 7.1) and how a reported value reads in words. The sensor unit
// reports a reading below range as 0 and above range as 65535; the station
// never shows those numbers as distances.
#ifndef RONNY_MODEL_IR_SENSORS_HPP
#define RONNY_MODEL_IR_SENSORS_HPP

#include <QString>
#include <cstdint>

#include "protocol/ronny_protocol.h"

namespace ronny::model {

struct IrSensorInfo {
    const char *name;  // "left rear"
    int minimumMm;     // shortest distance the sensor measures
    int maximumMm;     // longest distance the sensor measures
};

// Indexed by ronny_ir_sensor (the order of the distances in 0x40 / 0xB0).
const IrSensorInfo &irSensorInfo(int sensor);
// Its name in the station's language ("left rear", "vänster bak").
QString irSensorName(int sensor);

enum class IrReading { BelowRange, InRange, AboveRange };

IrReading classifyIrReading(uint16_t value);

// "123 mm", "below range (< 71 mm)" or "above range (> 304 mm)".
QString formatIrReading(int sensor, uint16_t value);

} // namespace ronny::model

#endif
