// Readers and writers of pin waveforms between the chips and the world:
// - DutyMeter: the share of time a PWM pin was high since the last look,
//   signed by a direction pin (a motor driver's view of PWM + DIR);
// - PulseMeter: the width of each high pulse on a pin (a servo's view);
// - EncoderSignals: an optical encoder's two channels in quadrature, from
//   how far its wheel turned, scheduled at the moments each edge happens.
#ifndef RONNY_EMU_PIN_SIGNALS_HPP
#define RONNY_EMU_PIN_SIGNALS_HPP

#include <functional>
#include <optional>
#include <vector>

#include "emu/chip.hpp"
#include "emu/gpio.hpp"

namespace ronny::emu {

// Every change of a pin, with its time (at most `limit` kept), as a logic
// analyser would record it: for the tests' measurements on the pins.
class PinRecorder {
public:
    struct Change {
        SimTime at;
        bool level;
    };
    PinRecorder(Chip &chip, Gpio &gpio, Pin pin, size_t limit = 200000);
    const std::vector<Change> &changes() const { return changes_; }
    bool level() const { return level_; }
    void clear() { changes_.clear(); }

private:
    std::vector<Change> changes_;
    size_t limit_;
    bool level_;
};

class DutyMeter {
public:
    // Without a direction pin the result is the plain duty, 0..1.
    DutyMeter(Chip &chip, Gpio &gpio, Pin pwm, std::optional<Pin> direction = std::nullopt, bool forwardLevel = true);

    // -1..1: high time (negative while the direction pin says backward)
    // over the time since the previous call.
    double take(SimTime now);

private:
    void accumulate(SimTime until);

    Chip &chip_;
    Pin pwm_;
    std::optional<Pin> direction_;
    bool forwardLevel_;
    bool high_ = false, forward_ = true;
    SimTime last_ = 0, since_ = 0;
    double signedHigh_ = 0.0;
};

class PulseMeter {
public:
    PulseMeter(Chip &chip, Gpio &gpio, Pin pin, std::function<void(SimTime width, SimTime end)> onPulse);

private:
    Chip &chip_;
    std::optional<SimTime> rose_;
};

class EncoderSignals {
public:
    // lowAtForwardRise: channel B's level when A rises while the wheel turns forward.
    EncoderSignals(Chip &chip, Gpio &gpio, Pin a, Pin b, bool lowAtForwardRise, double mmPerTick);

    // The wheel turned from `fromMm` to `toMm` (travel since power-on) at
    // an even speed over [from, to]: schedules every edge on A and B.
    void move(double fromMm, double toMm, SimTime from, SimTime to);
    int risingEdgesOfA() const { return risingA_; }

private:
    bool levelA(double phase) const;
    bool levelB(double phase) const;

    Chip &chip_;
    Gpio &gpio_;
    Pin a_, b_;
    double bOffset_;
    double mmPerTick_;
    int risingA_ = 0;
};

} // namespace ronny::emu

#endif
