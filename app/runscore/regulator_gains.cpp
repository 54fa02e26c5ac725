#include "runscore/regulator_gains.hpp"

namespace ronny::runscore {

std::string describe(const RegulatorGains &gains)
{
    return "KP " + std::to_string(gains.kp) + ", KD " + std::to_string(gains.kd) + ", trim " +
           std::to_string(gains.trim);
}

} // namespace ronny::runscore
