#include "sim/readings_2015.hpp"

extern "C" {
#include "core/sensor/ir_distance.h"
}

namespace ronny::sim {

Readings2015::Distances Readings2015::add(const uint16_t adc[RONNY_IR_COUNT])
{
    Distances report{};
    for (unsigned i = 0; i < RONNY_IR_COUNT; ++i) {
        const uint16_t sample = ir_distance_mm(ir_model_of_sensor(static_cast<ronny_ir_sensor>(i)), adc[i]);
        // The 2015 sum: 16 bits, so 65535 + d wraps to d - 1.
        const auto sum = static_cast<uint16_t>(previous_[i] + sample);
        report[i] = static_cast<uint16_t>(sum / 2u);
        previous_[i] = sample;
    }
    return report;
}

} // namespace ronny::sim
