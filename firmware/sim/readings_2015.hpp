// The 2015 sensor unit's rule for the distances of its 0x40, as a model of
// the rule (written from the board's description, not from its code), for
// running our control and communication units against the readings an
// original sensor unit would send them:
//
//   each 25 Hz sample of a sensor becomes millimetres at once, through the
//   same tables (the project's reproduce all 872 entries of 2015's), with
//   65535 for too far and 0 for too close; the report is the mean of the
//   sensor's last two such values, summed in 16 bits. So an out-of-range
//   marker wraps: far+far reads 32767, far+d reads (d-1)/2, close+d reads
//   d/2; and the sample memory starts at 0, so the first report is half
//   the distance.
//
// The project's own sensor unit averages the ADC values instead and never
// mixes a marker with a distance (docs/firmware.md, IR distances).
#ifndef RONNY_SIM_READINGS_2015_HPP
#define RONNY_SIM_READINGS_2015_HPP

#include <array>
#include <cstdint>

extern "C" {
#include "protocol/ronny_protocol.h"
}

namespace ronny::sim {

class Readings2015 {
public:
    using Distances = std::array<uint16_t, RONNY_IR_COUNT>;

    // One ADC round (0x40 order); the distances the 2015 unit would report.
    Distances add(const uint16_t adc[RONNY_IR_COUNT]);

private:
    Distances previous_{}; // the last sample of each sensor, in mm: 0 at power-on
};

} // namespace ronny::sim

#endif
