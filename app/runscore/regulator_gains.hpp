// The regulator settings the robot reports it runs (0x36): KP and KD as
// gains (the wire byte times RONNY_GAIN_UNIT, 3200 for byte 100) and the
// motor trim.
#ifndef RONNY_RUNSCORE_REGULATOR_GAINS_HPP
#define RONNY_RUNSCORE_REGULATOR_GAINS_HPP

#include <string>

namespace ronny::runscore {

struct RegulatorGains {
    int kp = 0;
    int kd = 0;
    int trim = 0;

    friend bool operator==(const RegulatorGains &a, const RegulatorGains &b)
    {
        return a.kp == b.kp && a.kd == b.kd && a.trim == b.trim;
    }
    friend bool operator!=(const RegulatorGains &a, const RegulatorGains &b) { return !(a == b); }
};

// "KP 3200, KD 4640, trim 4".
std::string describe(const RegulatorGains &gains);

} // namespace ronny::runscore

#endif
