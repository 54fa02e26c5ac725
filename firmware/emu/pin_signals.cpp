#include "emu/pin_signals.hpp"

#include <cmath>

namespace ronny::emu {

PinRecorder::PinRecorder(Chip &chip, Gpio &gpio, Pin pin, size_t limit) : limit_(limit), level_(gpio.level(pin))
{
    gpio.listen([this, &chip, pin](Pin changed, bool level, uint64_t cycle) {
        if (!(changed == pin))
            return;
        level_ = level;
        if (changes_.size() < limit_)
            changes_.push_back({chip.timeOfCycle(cycle), level});
    });
}

DutyMeter::DutyMeter(Chip &chip, Gpio &gpio, Pin pwm, std::optional<Pin> direction, bool forwardLevel)
    : chip_(chip), pwm_(pwm), direction_(direction), forwardLevel_(forwardLevel)
{
    high_ = gpio.level(pwm);
    forward_ = direction ? gpio.level(*direction) == forwardLevel : true;
    gpio.listen([this](Pin pin, bool level, uint64_t cycle) {
        if (!(pin == pwm_) && !(direction_ && pin == *direction_))
            return;
        accumulate(chip_.timeOfCycle(cycle));
        if (pin == pwm_)
            high_ = level;
        else
            forward_ = level == forwardLevel_;
    });
}

void DutyMeter::accumulate(SimTime until)
{
    if (until <= last_)
        return;
    if (high_)
        signedHigh_ += static_cast<double>(until - last_) * (forward_ ? 1.0 : -1.0);
    last_ = until;
}

double DutyMeter::take(SimTime now)
{
    accumulate(now);
    const SimTime span = now - since_;
    const double duty = span > 0 ? signedHigh_ / static_cast<double>(span) : (high_ ? (forward_ ? 1.0 : -1.0) : 0.0);
    since_ = now;
    signedHigh_ = 0.0;
    return duty;
}

PulseMeter::PulseMeter(Chip &chip, Gpio &gpio, Pin pin, std::function<void(SimTime, SimTime)> onPulse)
    : chip_(chip)
{
    gpio.listen([this, pin, onPulse](Pin changed, bool level, uint64_t cycle) {
        if (!(changed == pin))
            return;
        const SimTime at = chip_.timeOfCycle(cycle);
        if (level) {
            rose_ = at;
        } else if (rose_) {
            onPulse(at - *rose_, at);
            rose_.reset();
        }
    });
}

EncoderSignals::EncoderSignals(Chip &chip, Gpio &gpio, Pin a, Pin b, bool lowAtForwardRise, double mmPerTick)
    : chip_(chip), gpio_(gpio), a_(a), b_(b), bOffset_(lowAtForwardRise ? -0.25 : 0.25), mmPerTick_(mmPerTick)
{
    gpio_.drive(a_, levelA(0.0) ? Drive::High : Drive::Low);
    gpio_.drive(b_, levelB(0.0) ? Drive::High : Drive::Low);
}

namespace {
double fraction(double x) { return x - std::floor(x); }
} // namespace

bool EncoderSignals::levelA(double phase) const { return fraction(phase) < 0.5; }
bool EncoderSignals::levelB(double phase) const { return fraction(phase + bOffset_) < 0.5; }

void EncoderSignals::move(double fromMm, double toMm, SimTime from, SimTime to)
{
    const double start = fromMm / mmPerTick_, end = toMm / mmPerTick_;
    if (start == end)
        return;
    // Both channels change only at quarter ticks.
    const bool forward = end > start;
    const double step = forward ? 0.25 : -0.25;
    double quarter = forward ? std::floor(start * 4.0 + 1.0) / 4.0 : std::ceil(start * 4.0 - 1.0) / 4.0;
    for (; forward ? quarter <= end : quarter >= end; quarter += step) {
        const double share = (quarter - start) / (end - start);
        const SimTime at = from + static_cast<SimTime>(std::llround(share * static_cast<double>(to - from)));
        const double after = quarter + step * 1e-3;
        const bool a = levelA(after), b = levelB(after);
        if (a && !levelA(quarter - step * 1e-3))
            ++risingA_;
        chip_.atTime(at, [this, a, b] {
            gpio_.drive(a_, a ? Drive::High : Drive::Low);
            gpio_.drive(b_, b ? Drive::High : Drive::Low);
        });
    }
}

} // namespace ronny::emu
