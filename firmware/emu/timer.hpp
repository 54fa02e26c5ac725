// The ATmega1284P timer/counters: Timer0 and Timer2 (8 bit), Timer1 and
// Timer3 (16 bit), as the datasheet's chapters describe them: all waveform
// generation modes (normal, CTC with OCRnA or ICRn as TOP, fast PWM,
// phase-correct and phase- and frequency-correct PWM with their fixed or
// register TOPs), the prescalers (Timer2 has its own table), the compare
// outputs on their pins in every COM mode, double-buffered OCR registers in
// the PWM modes, the 16-bit TEMP register, the overflow, compare and capture
// flags with their interrupts, and the force-output-compare strobes.
//
// The counter is not ticked one clock at a time: its value follows from the
// clocks since the last event, and the model schedules the next clock at
// which something happens (a compare match, TOP, BOTTOM, an output edge).
//
// Not modelled (a warning names the firmware that uses it): external clock
// inputs (T0, T1, T3), Timer2's asynchronous 32 kHz mode, input capture from
// the ICP pin, the prescaler reset bits of GTCCR.
#ifndef RONNY_EMU_TIMER_HPP
#define RONNY_EMU_TIMER_HPP

#include <array>
#include <cstdint>
#include <memory>
#include <optional>

#include "emu/chip.hpp"
#include "emu/gpio.hpp"

namespace ronny::emu {

struct TimerSpec {
    int index = 0;
    bool sixteenBit = false;
    mega::Address tccrA = 0, tccrB = 0, tccrC = 0, tcnt = 0, ocrA = 0, ocrB = 0, icr = 0;
    uint8_t vectorCompA = 0, vectorCompB = 0, vectorOverflow = 0, vectorCapture = 0;
    Pin outputA, outputB;
    bool ownPrescaler = false; // Timer2's table: 1, 8, 32, 64, 128, 256, 1024
};

// The four timers of the ATmega1284P.
TimerSpec timerSpec(int index);

class Timer {
public:
    Timer(Chip &chip, Gpio &gpio, const TimerSpec &spec);

    // For tests and diagnostics.
    const InterruptLine &compareLine(int channel) const { return *compare_[channel]; }
    const InterruptLine &overflowLine() const { return *overflow_; }
    uint16_t count() const;
    uint32_t prescaler() const;
    uint16_t top() const;

private:
    enum class Kind { Normal, Ctc, Fast, PhaseCorrect, PhaseFrequencyCorrect, Reserved };
    enum class TopSource { Fixed, OcrA, Icr };
    struct Mode {
        Kind kind = Kind::Normal;
        TopSource topSource = TopSource::Fixed;
        uint16_t fixedTop = 0xFF;
        int number = 0; // WGM
    };

    Mode mode() const { return mode_; }
    Mode decodeMode() const;
    uint16_t maximum() const { return spec_.sixteenBit ? 0xFFFF : 0xFF; }
    bool pwm() const;
    bool dualSlope() const;
    uint64_t currentTick() const;

    // Register access.
    void installRegisters();
    void installWide(mega::Address low, uint16_t (Timer::*get)() const, void (Timer::*set)(uint16_t), bool readThroughTemp);
    void writeControl(mega::Address address, uint8_t value);
    void writeOcr(int channel, uint16_t value);
    void writeIcr(uint16_t value);
    void writeCount(uint16_t value);
    uint16_t ocrA() const { return ocrBuffer_[0]; }
    uint16_t ocrB() const { return ocrBuffer_[1]; }
    uint16_t icrValue() const { return icr_; }
    void setOcrA(uint16_t value) { writeOcr(0, value); }
    void setOcrB(uint16_t value) { writeOcr(1, value); }
    void forceCompare(uint8_t strobes);

    // Which clocks need an event of their own (an interrupt enabled, an
    // output to move, a buffer to load). Flags of the others are set when
    // the counter passes them anyway (lazily, before anyone can look).
    struct Needs {
        bool top = false, bottom = false;
        bool compare[2] = {false, false};
        bool falling[2] = {false, false}; // fast PWM: the output drops after OCR
    };
    // Computed once per change of what it depends on (the mode, COM bits,
    // TIMSK, OCR and ICR): every timer edge asks.
    const Needs &needs() const;
    Needs computeNeeds() const;
    void invalidateNeeds() { needsValid_ = false; }
    bool enabled(int bit) const;
    std::optional<uint16_t> overflowValue() const;

    // The counter.
    void sync();
    void advance(uint64_t ticks);
    void advanceSettingFlags(uint64_t ticks, const Needs &needs);
    uint64_t ticksUntilEntering(uint16_t value) const;
    void reschedule();
    void onEvent(uint64_t generation);
    void enterValue(uint16_t before);
    void updateBuffers();

    // Outputs.
    int com(int channel) const;
    bool connected(int channel) const;
    bool pwmLevel(int channel) const;
    void compareMatch(int channel);
    void updatePins();

    Chip &chip_;
    Gpio &gpio_;
    TimerSpec spec_;
    std::unique_ptr<InterruptLine> overflow_, compare_[2], capture_;

    uint16_t count_ = 0;
    bool up_ = true;
    uint64_t stateTick_ = 0;
    uint64_t nextEventTick_ = 0;
    bool eventPending_ = false;
    uint64_t generation_ = 0;
    uint32_t prescaler_ = 0; // 0: stopped
    Mode mode_;
    uint16_t ocr_[2] = {0, 0};       // in use
    uint16_t ocrBuffer_[2] = {0, 0}; // written (the same outside the PWM modes)
    uint16_t icr_ = 0;
    uint8_t temp_ = 0;
    bool outputLevel_[2] = {false, false}; // the compare output registers (non-PWM and toggle modes)
    mutable Needs needs_;
    mutable bool needsValid_ = false;
    // What updatePins() last gave each output pin (-1: nothing yet): a
    // timer edge that leaves a pin as it was costs the port nothing.
    int pinState_[2] = {-1, -1};
};

} // namespace ronny::emu

#endif
