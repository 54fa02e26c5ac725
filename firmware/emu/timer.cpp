#include "emu/timer.hpp"

#include <algorithm>
#include <limits>
#include <string>

namespace ronny::emu {

namespace {

constexpr uint64_t kNever = std::numeric_limits<uint64_t>::max();

uint32_t prescalerOf(int cs, bool ownTable)
{
    static constexpr uint32_t kShared[8] = {0, 1, 8, 64, 256, 1024, 0, 0};
    static constexpr uint32_t kOwn[8] = {0, 1, 8, 32, 64, 128, 256, 1024};
    return (ownTable ? kOwn : kShared)[cs & 7];
}

} // namespace

TimerSpec timerSpec(int index)
{
    using namespace mega;
    TimerSpec spec;
    spec.index = index;
    switch (index) {
    case 0:
        spec.tccrA = kTccr0a, spec.tccrB = kTccr0b, spec.tcnt = kTcnt0, spec.ocrA = kOcr0a, spec.ocrB = kOcr0b;
        spec.vectorCompA = vector::kTimer0CompA, spec.vectorCompB = vector::kTimer0CompB;
        spec.vectorOverflow = vector::kTimer0Ovf;
        spec.outputA = pins::pb(3), spec.outputB = pins::pb(4);
        break;
    case 1:
        spec.sixteenBit = true;
        spec.tccrA = kTccr1a, spec.tccrB = kTccr1b, spec.tccrC = kTccr1c, spec.tcnt = kTcnt1, spec.icr = kIcr1;
        spec.ocrA = kOcr1a, spec.ocrB = kOcr1b;
        spec.vectorCompA = vector::kTimer1CompA, spec.vectorCompB = vector::kTimer1CompB;
        spec.vectorOverflow = vector::kTimer1Ovf, spec.vectorCapture = vector::kTimer1Capt;
        spec.outputA = pins::pd(5), spec.outputB = pins::pd(4);
        break;
    case 2:
        spec.tccrA = kTccr2a, spec.tccrB = kTccr2b, spec.tcnt = kTcnt2, spec.ocrA = kOcr2a, spec.ocrB = kOcr2b;
        spec.vectorCompA = vector::kTimer2CompA, spec.vectorCompB = vector::kTimer2CompB;
        spec.vectorOverflow = vector::kTimer2Ovf;
        spec.outputA = pins::pd(7), spec.outputB = pins::pd(6);
        spec.ownPrescaler = true;
        break;
    default:
        spec.index = 3;
        spec.sixteenBit = true;
        spec.tccrA = kTccr3a, spec.tccrB = kTccr3b, spec.tccrC = kTccr3c, spec.tcnt = kTcnt3, spec.icr = kIcr3;
        spec.ocrA = kOcr3a, spec.ocrB = kOcr3b;
        spec.vectorCompA = vector::kTimer3CompA, spec.vectorCompB = vector::kTimer3CompB;
        spec.vectorOverflow = vector::kTimer3Ovf, spec.vectorCapture = vector::kTimer3Capt;
        spec.outputA = pins::pb(6), spec.outputB = pins::pb(7);
        break;
    }
    return spec;
}

Timer::Timer(Chip &chip, Gpio &gpio, const TimerSpec &spec) : chip_(chip), gpio_(gpio), spec_(spec)
{
    const mega::Address tifr = mega::tifrOf(spec.index), timsk = mega::timskOf(spec.index);
    overflow_ = std::make_unique<InterruptLine>(chip, spec.vectorOverflow, RegisterBit{timsk, mega::kTov},
                                                RegisterBit{tifr, mega::kTov});
    compare_[0] = std::make_unique<InterruptLine>(chip, spec.vectorCompA, RegisterBit{timsk, mega::kOcfA},
                                                  RegisterBit{tifr, mega::kOcfA});
    compare_[1] = std::make_unique<InterruptLine>(chip, spec.vectorCompB, RegisterBit{timsk, mega::kOcfB},
                                                  RegisterBit{tifr, mega::kOcfB});
    if (spec.sixteenBit) {
        capture_ = std::make_unique<InterruptLine>(chip, spec.vectorCapture, RegisterBit{timsk, mega::kIcf},
                                                   RegisterBit{tifr, mega::kIcf});
    }
    installRegisters();
}

// ---- registers -------------------------------------------------------------------

void Timer::installRegisters()
{
    // Every register this model owns starts at its reset value, zero.
    for (mega::Address address : {spec_.tccrA, spec_.tccrB, spec_.tccrC, mega::tifrOf(spec_.index), mega::timskOf(spec_.index)}) {
        if (address != 0)
            chip_.reg(address) = 0;
    }
    for (mega::Address address : {spec_.tccrA, spec_.tccrB, spec_.tccrC}) {
        if (address == 0)
            continue;
        chip_.onRead(address, [this, address] { return chip_.reg(address); });
        chip_.onWrite(address, [this, address](uint8_t value) { writeControl(address, value); });
    }
    const mega::Address tifr = mega::tifrOf(spec_.index), timsk = mega::timskOf(spec_.index);
    chip_.onRead(tifr, [this, tifr] {
        sync(); // flags the counter passed without an event of their own
        return chip_.reg(tifr);
    });
    chip_.onWrite(tifr, [this](uint8_t value) {
        if (value & (1u << mega::kTov))
            overflow_->clear();
        if (value & (1u << mega::kOcfA))
            compare_[0]->clear();
        if (value & (1u << mega::kOcfB))
            compare_[1]->clear();
        if (capture_ && (value & (1u << mega::kIcf)))
            capture_->clear();
    });
    chip_.onRead(timsk, [this, timsk] { return chip_.reg(timsk); });
    chip_.onWrite(timsk, [this, timsk](uint8_t value) {
        sync();
        chip_.reg(timsk) = value;
        invalidateNeeds();
        reschedule();
        overflow_->refresh();
        compare_[0]->refresh();
        compare_[1]->refresh();
        if (capture_)
            capture_->refresh();
    });
    if (spec_.sixteenBit) {
        installWide(spec_.tcnt, &Timer::count, &Timer::writeCount, true);
        installWide(spec_.icr, &Timer::icrValue, &Timer::writeIcr, true);
        installWide(spec_.ocrA, &Timer::ocrA, &Timer::setOcrA, false);
        installWide(spec_.ocrB, &Timer::ocrB, &Timer::setOcrB, false);
    } else {
        chip_.onRead(spec_.tcnt, [this] { return static_cast<uint8_t>(count()); });
        chip_.onWrite(spec_.tcnt, [this](uint8_t value) { writeCount(value); });
        chip_.onRead(spec_.ocrA, [this] { return static_cast<uint8_t>(ocrBuffer_[0]); });
        chip_.onWrite(spec_.ocrA, [this](uint8_t value) { writeOcr(0, value); });
        chip_.onRead(spec_.ocrB, [this] { return static_cast<uint8_t>(ocrBuffer_[1]); });
        chip_.onWrite(spec_.ocrB, [this](uint8_t value) { writeOcr(1, value); });
    }
    if (spec_.ownPrescaler) {
        chip_.onRead(mega::kAssr, [this] { return chip_.reg(mega::kAssr); });
        chip_.onWrite(mega::kAssr, [this](uint8_t value) {
            chip_.reg(mega::kAssr) = value;
            if (value & 0x60)
                chip_.warn("Timer2's asynchronous (32 kHz crystal) mode is not emulated");
        });
    }
    if (spec_.index == 0) { // GTCCR belongs to all timers; one of them answers for it
        chip_.onRead(mega::kGtccr, [this] { return chip_.reg(mega::kGtccr); });
        chip_.onWrite(mega::kGtccr, [this](uint8_t value) {
            if (value != 0)
                chip_.warn("GTCCR (prescaler reset, timer synchronisation) is not emulated");
        });
    }
}

// The datasheet's 16-bit access: the high byte goes through TEMP, written
// before and read after the low byte (OCR reads skip TEMP).
void Timer::installWide(mega::Address low, uint16_t (Timer::*get)() const, void (Timer::*set)(uint16_t),
                        bool readThroughTemp)
{
    chip_.onWrite(static_cast<mega::Address>(low + 1), [this](uint8_t value) { temp_ = value; });
    chip_.onWrite(low, [this, set](uint8_t value) { (this->*set)(static_cast<uint16_t>((temp_ << 8) | value)); });
    chip_.onRead(low, [this, get, readThroughTemp] {
        const uint16_t value = (this->*get)();
        if (readThroughTemp)
            temp_ = static_cast<uint8_t>(value >> 8);
        return static_cast<uint8_t>(value);
    });
    chip_.onRead(static_cast<mega::Address>(low + 1), [this, get, readThroughTemp] {
        return readThroughTemp ? temp_ : static_cast<uint8_t>((this->*get)() >> 8);
    });
}

Timer::Mode Timer::decodeMode() const
{
    const uint8_t a = chip_.reg(spec_.tccrA), b = chip_.reg(spec_.tccrB);
    Mode m;
    if (!spec_.sixteenBit) {
        m.number = (a & 3) | (((b >> 3) & 1) << 2);
        switch (m.number) {
        case 0: m.kind = Kind::Normal; break;
        case 1: m.kind = Kind::PhaseCorrect; break;
        case 2: m.kind = Kind::Ctc, m.topSource = TopSource::OcrA; break;
        case 3: m.kind = Kind::Fast; break;
        case 5: m.kind = Kind::PhaseCorrect, m.topSource = TopSource::OcrA; break;
        case 7: m.kind = Kind::Fast, m.topSource = TopSource::OcrA; break;
        default: m.kind = Kind::Reserved; break;
        }
        return m;
    }
    m.number = (a & 3) | (((b >> 3) & 3) << 2);
    static constexpr uint16_t kBits[4] = {0xFFFF, 0x00FF, 0x01FF, 0x03FF};
    switch (m.number) {
    case 0: m.kind = Kind::Normal, m.fixedTop = 0xFFFF; break;
    case 1:
    case 2:
    case 3: m.kind = Kind::PhaseCorrect, m.fixedTop = kBits[m.number]; break;
    case 4: m.kind = Kind::Ctc, m.topSource = TopSource::OcrA; break;
    case 5:
    case 6:
    case 7: m.kind = Kind::Fast, m.fixedTop = kBits[m.number - 4]; break;
    case 8: m.kind = Kind::PhaseFrequencyCorrect, m.topSource = TopSource::Icr; break;
    case 9: m.kind = Kind::PhaseFrequencyCorrect, m.topSource = TopSource::OcrA; break;
    case 10: m.kind = Kind::PhaseCorrect, m.topSource = TopSource::Icr; break;
    case 11: m.kind = Kind::PhaseCorrect, m.topSource = TopSource::OcrA; break;
    case 12: m.kind = Kind::Ctc, m.topSource = TopSource::Icr; break;
    case 14: m.kind = Kind::Fast, m.topSource = TopSource::Icr; break;
    case 15: m.kind = Kind::Fast, m.topSource = TopSource::OcrA; break;
    default: m.kind = Kind::Reserved; break;
    }
    return m;
}

bool Timer::pwm() const
{
    const Kind kind = mode_.kind;
    return kind == Kind::Fast || kind == Kind::PhaseCorrect || kind == Kind::PhaseFrequencyCorrect;
}

bool Timer::dualSlope() const
{
    const Kind kind = mode_.kind;
    return kind == Kind::PhaseCorrect || kind == Kind::PhaseFrequencyCorrect;
}

uint16_t Timer::top() const
{
    const Mode m = mode();
    switch (m.topSource) {
    case TopSource::OcrA: return ocr_[0];
    case TopSource::Icr: return icr_;
    case TopSource::Fixed: break;
    }
    return m.fixedTop;
}

uint32_t Timer::prescaler() const { return prescaler_; }

uint64_t Timer::currentTick() const { return prescaler_ ? chip_.cycle() / prescaler_ : 0; }

void Timer::writeControl(mega::Address address, uint8_t value)
{
    sync();
    // Force-output-compare strobes read as zero.
    uint8_t strobes = 0;
    if ((!spec_.sixteenBit && address == spec_.tccrB) || (spec_.sixteenBit && address == spec_.tccrC)) {
        strobes = static_cast<uint8_t>((value >> 6) & 3);
        value &= 0x3F;
    }
    chip_.reg(address) = value;
    mode_ = decodeMode();
    invalidateNeeds();
    const int cs = chip_.reg(spec_.tccrB) & 7;
    const uint32_t prescaler = prescalerOf(cs, spec_.ownPrescaler);
    if (prescaler == 0 && cs != 0)
        chip_.warn("Timer" + std::to_string(spec_.index) + " clocked from its T pin: external clocks are not emulated");
    if (prescaler != prescaler_) {
        prescaler_ = prescaler;
        stateTick_ = currentTick();
    }
    if (mode().kind == Kind::Reserved)
        chip_.warn("Timer" + std::to_string(spec_.index) + " set to a reserved waveform mode");
    if (!pwm()) {
        ocr_[0] = ocrBuffer_[0];
        ocr_[1] = ocrBuffer_[1];
    }
    forceCompare(strobes);
    reschedule();
    updatePins();
}

void Timer::writeOcr(int channel, uint16_t value)
{
    sync();
    ocrBuffer_[channel] = value;
    if (!pwm())
        ocr_[channel] = value;
    invalidateNeeds();
    reschedule();
    updatePins();
}

void Timer::writeIcr(uint16_t value)
{
    sync();
    icr_ = value;
    invalidateNeeds();
    reschedule();
}

void Timer::writeCount(uint16_t value)
{
    sync();
    count_ = static_cast<uint16_t>(value & maximum());
    reschedule();
    updatePins();
}

uint16_t Timer::count() const
{
    const_cast<Timer *>(this)->sync();
    return count_;
}

void Timer::forceCompare(uint8_t strobes)
{
    if (pwm())
        return; // the strobes only act in the non-PWM modes
    for (int channel = 0; channel < 2; ++channel) {
        if (strobes & (channel == 0 ? 2 : 1))
            compareMatch(channel);
    }
}

// ---- the counter --------------------------------------------------------------

void Timer::sync()
{
    if (prescaler_ == 0)
        return;
    uint64_t tick = currentTick();
    if (eventPending_ && tick >= nextEventTick_)
        tick = nextEventTick_ - 1; // that clock is the event's to process
    if (tick > stateTick_) {
        advanceSettingFlags(tick - stateTick_, needs());
        stateTick_ = tick;
    }
}

void Timer::advance(uint64_t ticks)
{
    const uint16_t t = top();
    if (dualSlope()) {
        if (t == 0) {
            count_ = 0;
            return;
        }
        const uint64_t period = 2 * uint64_t{t};
        const uint64_t position = up_ ? std::min<uint64_t>(count_, t) : period - std::min<uint64_t>(count_, t);
        const uint64_t next = (position + ticks) % period;
        up_ = next < t;
        count_ = static_cast<uint16_t>(up_ ? next : period - next);
        return;
    }
    up_ = true;
    uint64_t value = count_;
    if (value > t) { // TOP was set below the count: up to MAX first, then wrap
        const uint64_t toWrap = maximum() - value + 1;
        if (ticks < toWrap) {
            count_ = static_cast<uint16_t>(value + ticks);
            return;
        }
        ticks -= toWrap;
        value = 0;
    }
    count_ = static_cast<uint16_t>((value + ticks) % (uint64_t{t} + 1));
}

uint64_t Timer::ticksUntilEntering(uint16_t value) const
{
    const uint16_t t = top();
    if (dualSlope()) {
        if (t == 0 || value > t)
            return kNever;
        const uint64_t period = 2 * uint64_t{t};
        const uint64_t position = up_ ? std::min<uint64_t>(count_, t) : period - std::min<uint64_t>(count_, t);
        uint64_t best = kNever;
        for (const uint64_t target : {uint64_t{value}, (period - value) % period}) {
            uint64_t distance = (target + period - position) % period;
            if (distance == 0)
                distance = period;
            best = std::min(best, distance);
        }
        return best;
    }
    if (count_ > t) {
        if (value > count_)
            return value - count_;
        return value <= t ? (maximum() - count_ + 1) + value : kNever;
    }
    if (value > t)
        return kNever;
    if (value > count_)
        return value - count_;
    return (t - count_ + 1) + value;
}

bool Timer::enabled(int bit) const { return (chip_.reg(mega::timskOf(spec_.index)) >> bit) & 1; }

// The value whose arrival sets TOV in this mode (none: CTC below MAX).
std::optional<uint16_t> Timer::overflowValue() const
{
    switch (mode_.kind) {
    case Kind::Normal: return 0;
    case Kind::Ctc: return top() == maximum() ? std::optional<uint16_t>(0) : std::nullopt;
    case Kind::Fast: return top();
    case Kind::PhaseCorrect:
    case Kind::PhaseFrequencyCorrect: return 0;
    case Kind::Reserved: break;
    }
    return std::nullopt;
}

const Timer::Needs &Timer::needs() const
{
    if (!needsValid_) {
        needs_ = computeNeeds();
        needsValid_ = true;
    }
    return needs_;
}

Timer::Needs Timer::computeNeeds() const
{
    Needs n;
    const bool buffered = pwm() && (ocr_[0] != ocrBuffer_[0] || ocr_[1] != ocrBuffer_[1]);
    const bool overflow = enabled(mega::kTov);
    const auto overflowAt = overflowValue();
    const uint16_t t = top();
    const bool captureAtTop = capture_ && mode_.topSource == TopSource::Icr && enabled(mega::kIcf);
    n.top = buffered || (overflow && overflowAt == t) || captureAtTop;
    n.bottom = buffered || (overflow && overflowAt == 0);
    for (int channel = 0; channel < 2; ++channel) {
        const bool out = connected(channel);
        const bool level = pwm() && com(channel) >= 2;
        n.compare[channel] = enabled(channel == 0 ? mega::kOcfA : mega::kOcfB) || (out && !(mode_.kind == Kind::Fast && level));
        n.falling[channel] = out && level && mode_.kind == Kind::Fast && ocr_[channel] < t;
        if (out && level && mode_.kind == Kind::Fast)
            n.bottom = true; // the output rises at BOTTOM
    }
    return n;
}

void Timer::advanceSettingFlags(uint64_t ticks, const Needs &n)
{
    // Flags no event was scheduled for: set if the counter gets there now.
    if (const auto at = overflowValue(); at && !(*at == 0 ? n.bottom : n.top) && ticksUntilEntering(*at) <= ticks)
        overflow_->raise();
    if (capture_ && mode_.topSource == TopSource::Icr && !n.top && ticksUntilEntering(top()) <= ticks)
        capture_->raise();
    for (int channel = 0; channel < 2; ++channel) {
        if (!n.compare[channel] && ticksUntilEntering(ocr_[channel]) <= ticks)
            compare_[channel]->raise();
    }
    advance(ticks);
}

void Timer::reschedule()
{
    ++generation_;
    eventPending_ = false;
    if (prescaler_ == 0 || mode().kind == Kind::Reserved)
        return;
    const Needs n = needs();
    const uint16_t t = top();
    uint64_t ticks = kNever;
    if (n.top)
        ticks = std::min(ticks, ticksUntilEntering(t));
    if (n.bottom)
        ticks = std::min(ticks, ticksUntilEntering(0));
    for (int channel = 0; channel < 2; ++channel) {
        if (n.compare[channel])
            ticks = std::min(ticks, ticksUntilEntering(ocr_[channel]));
        if (n.falling[channel])
            ticks = std::min(ticks, ticksUntilEntering(static_cast<uint16_t>(ocr_[channel] + 1)));
    }
    if (ticks == kNever)
        return;
    nextEventTick_ = stateTick_ + ticks;
    eventPending_ = true;
    const uint64_t generation = generation_;
    chip_.at(nextEventTick_ * prescaler_, [this, generation] { onEvent(generation); });
}

void Timer::onEvent(uint64_t generation)
{
    if (generation != generation_)
        return;
    // Up to the clock before the event (lazy flags on the way), then the event's clock.
    advanceSettingFlags(nextEventTick_ - stateTick_ - 1, needs());
    const uint16_t before = count_;
    advance(1);
    stateTick_ = nextEventTick_;
    eventPending_ = false;
    enterValue(before);
    reschedule();
}

void Timer::updateBuffers()
{
    if (ocr_[0] == ocrBuffer_[0] && ocr_[1] == ocrBuffer_[1])
        return;
    ocr_[0] = ocrBuffer_[0];
    ocr_[1] = ocrBuffer_[1];
    invalidateNeeds();
}

// The counter has just taken its new value: the flags, buffers and outputs
// of that clock, as the datasheet's mode tables give them.
void Timer::enterValue(uint16_t before)
{
    const Mode m = mode();
    const uint16_t t = top();
    const bool atTop = count_ == t, atBottom = count_ == 0;
    switch (m.kind) {
    case Kind::Normal:
        if (atBottom)
            overflow_->raise();
        break;
    case Kind::Ctc:
        if (atBottom && (before > t || t == maximum()))
            overflow_->raise();
        break;
    case Kind::Fast:
        if (atBottom)
            updateBuffers();
        if (count_ == top())
            overflow_->raise();
        break;
    case Kind::PhaseCorrect:
        if (atTop)
            updateBuffers();
        if (atBottom)
            overflow_->raise();
        break;
    case Kind::PhaseFrequencyCorrect:
        if (atBottom) {
            updateBuffers();
            overflow_->raise();
        }
        break;
    case Kind::Reserved: return;
    }
    if (capture_ && m.topSource == TopSource::Icr && count_ == top())
        capture_->raise();
    for (int channel = 0; channel < 2; ++channel) {
        if (count_ == ocr_[channel]) {
            compare_[channel]->raise();
            compareMatch(channel);
        }
    }
    updatePins();
}

// ---- outputs -------------------------------------------------------------------

int Timer::com(int channel) const { return (chip_.reg(spec_.tccrA) >> (channel == 0 ? 6 : 4)) & 3; }

namespace {
// COMnA = 1 toggles OCnA in the PWM modes whose TOP is OCRnA; otherwise the
// pin is disconnected (the datasheet's compare output mode tables).
bool toggleInPwm(bool sixteenBit, int wgm, int channel)
{
    if (channel != 0)
        return false;
    return sixteenBit ? (wgm == 9 || wgm == 11 || wgm == 14 || wgm == 15) : (wgm == 5 || wgm == 7);
}
} // namespace

bool Timer::connected(int channel) const
{
    const int c = com(channel);
    if (c == 0)
        return false;
    if (!pwm() || c >= 2)
        return true;
    return toggleInPwm(spec_.sixteenBit, mode().number, channel);
}

bool Timer::pwmLevel(int channel) const
{
    const uint16_t compare = ocr_[channel];
    const bool high = mode().kind == Kind::Fast ? count_ <= compare : (up_ ? count_ < compare : count_ <= compare);
    return com(channel) == 3 ? !high : high;
}

void Timer::compareMatch(int channel)
{
    const int c = com(channel);
    if (!pwm()) {
        if (c == 1)
            outputLevel_[channel] = !outputLevel_[channel];
        else if (c == 2)
            outputLevel_[channel] = false;
        else if (c == 3)
            outputLevel_[channel] = true;
    } else if (c == 1 && toggleInPwm(spec_.sixteenBit, mode().number, channel)) {
        outputLevel_[channel] = !outputLevel_[channel];
    }
}

void Timer::updatePins()
{
    for (int channel = 0; channel < 2; ++channel) {
        const bool on = connected(channel);
        const bool level = pwm() && com(channel) >= 2 ? pwmLevel(channel) : outputLevel_[channel];
        const int state = (on ? 2 : 0) | (level ? 1 : 0);
        if (state == pinState_[channel])
            continue;
        pinState_[channel] = state;
        gpio_.takeOver(channel == 0 ? spec_.outputA : spec_.outputB, on, level);
    }
}

} // namespace ronny::emu
