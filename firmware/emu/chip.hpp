// One emulated ATmega1284P: simavr's CPU core (instructions, SREG, stack,
// interrupt dispatch) running one firmware image at its clock, with the
// peripherals the robot uses replaced by this emulator's own models
// (chip_peripherals.hpp). The chip keeps its own queue of events in CPU
// cycles for those models, watches for crashes and paints its free RAM at
// reset to measure the stack.
//
// Crashes (the chip stops, crash() says why, where and when):
// - the program counter leaves the loaded code (a bad jump or return);
// - SLEEP with interrupts disabled (nothing could ever wake the chip);
// - the stack pointer runs into .data/.bss;
// - what simavr's core refuses: an invalid opcode, a write outside RAM.
#ifndef RONNY_EMU_CHIP_HPP
#define RONNY_EMU_CHIP_HPP

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "emu/atmega1284p.hpp"
#include "emu/elf_image.hpp"
#include "emu/event_queue.hpp"
#include "sim/sim_time.hpp"

struct avr_t;
struct avr_int_vector_t;

namespace ronny::emu {

class IdleLoop;

using sim::SimTime;

struct Crash {
    std::string unit;
    std::string reason;
    uint32_t pc = 0;   // byte address
    SimTime at = 0;
    std::string describe() const; // "sensor unit crashed at 1.234567 s, PC 0x1a2c: ..."
};

struct StackUsage {
    uint16_t dataEnd = 0;      // first address after .data/.bss
    uint16_t deepest = 0;      // lowest address the stack has written (the paint's first change)
    int freeBytes() const { return static_cast<int>(deepest) - static_cast<int>(dataEnd); }
    int usedBytes() const { return mega::kRamEnd + 1 - deepest; }
};

// A bit of a register: an interrupt's enable or flag bit.
struct RegisterBit {
    mega::Address address = 0; // 0: none
    int bit = 0;
};

class Chip;

// One interrupt source. The flag lives either in a register (set here,
// cleared when the CPU enters the handler or writes 1 to it, as the
// datasheet says for most flags) or, for `external` sources (TWINT, RXC,
// UDRE), in the peripheral, which raises and clears it.
class InterruptLine {
public:
    InterruptLine(Chip &chip, uint8_t vector, RegisterBit enable, RegisterBit flag);
    ~InterruptLine();
    InterruptLine(const InterruptLine &) = delete;
    InterruptLine &operator=(const InterruptLine &) = delete;

    void raise();
    void clear();
    bool flagged() const;
    // For flags kept by the peripheral: whether the request stands.
    void setRequest(bool on);
    // Re-arms the request after the handler returned without clearing it,
    // or the enable bit was set while the flag already was.
    void refresh();
    // How often the source asked while its interrupt was enabled: for a
    // timer, the rate at which its handler runs.
    uint64_t requestsWhileEnabled() const { return requestsWhileEnabled_; }

private:
    Chip &chip_;
    std::unique_ptr<avr_int_vector_t> vector_;
    bool external_;
    bool request_ = false;
    uint64_t requestsWhileEnabled_ = 0;
};

class Chip {
public:
    // Throws ImageError (never for a good image).
    Chip(std::string unit, const ElfImage &image, uint32_t frequencyHz);
    ~Chip();
    Chip(const Chip &) = delete;
    Chip &operator=(const Chip &) = delete;

    const std::string &unit() const { return unit_; }
    uint32_t frequencyHz() const { return hz_; }
    const ElfImage &image() const { return image_; }

    // ---- Time.
    uint64_t cycle() const;
    // The cycle something happens at for the peripheral models: inside an
    // event, the cycle it was due (events run at the first instruction
    // boundary after it); otherwise the current cycle.
    uint64_t exactCycle() const { return inEvent_ ? events_.current() : cycle(); }
    SimTime timeOfCycle(uint64_t cycle) const;
    uint64_t firstCycleAtOrAfter(SimTime time) const;
    SimTime now() const { return timeOfCycle(cycle()); }

    // ---- Running: executes instructions and due events until `cycle`.
    void runUntilCycle(uint64_t cycle);
    void runUntil(SimTime time) { runUntilCycle(firstCycleAtOrAfter(time)); }
    bool crashed() const { return crash_.has_value(); }
    const std::optional<Crash> &crash() const { return crash_; }
    // Asleep (SLEEP with interrupts on): only an event or another chip can
    // wake it, so it needs no time of the host until then.
    bool asleep() const;
    // Asleep or in an idle loop: the earliest moment up to which running
    // the chip runs its next event (the largest SimTime: it has none).
    SimTime nextWakeTime() const;
    // Counting the instructions makes the core stop after each one (about a
    // tenth slower); off, simavr's core runs many in one call and
    // instructions() stays 0. The chip does the same either way.
    void countInstructions(bool on)
    {
        countInstructions_ = on;
        idleLoops_ = idleLoops_ && !on;
    }
    uint64_t instructions() const { return instructions_; }
    // Idle loops (idle_loop.hpp): with this on, a CPU found going round a
    // loop without effect is not run until something would reach it; its
    // registers and RAM then lag behind its clock until settle(). Only for
    // an owner that settles the chip before anyone looks at them (the
    // robot does, at the end of each runUntil); off while counting.
    void skipIdleLoops(bool on) { idleLoops_ = on && !countInstructions_; }
    void settle();
    bool inIdleLoop() const { return idle_ == IdleState::Locked; }
    // How many times an idle loop was found.
    uint64_t idleLoopsFound() const { return idleRounds_; }

    // ---- For the peripheral models.
    uint8_t &reg(mega::Address address) { return data_[address]; }
    uint8_t reg(mega::Address address) const { return data_[address]; }
    void onRead(mega::Address address, std::function<uint8_t()> read);
    void onWrite(mega::Address address, std::function<void(uint8_t)> write);
    void at(uint64_t cycle, std::function<void()> action);
    void atTime(SimTime time, std::function<void()> action) { at(firstCycleAtOrAfter(time), std::move(action)); }
    avr_t *avr() { return avr_; }
    uint32_t pc() const;
    uint16_t sp() const;
    bool interruptsEnabled() const;
    // A hardware rule the firmware broke that the real chip would not
    // report (e.g. two references on AREF); collected, printed once.
    void warn(const std::string &what);
    const std::vector<std::string> &warnings() const { return warnings_; }

    // ---- Stack.
    StackUsage stackUsage() const;

    // Stops the chip with a crash report.
    void fail(const std::string &reason);
    // What simavr's core reported when it stopped (its log at LOG_ERROR).
    void coreStopped(const std::string &message);

private:
    friend class InterruptLine;
    static uint8_t readTrampoline(avr_t *avr, uint16_t address, void *param);
    static void writeTrampoline(avr_t *avr, uint16_t address, uint8_t value, void *param);
    void installTraps();
    void runPowerOnInstruction();
    void runInstructions();
    void runWatchedInstructions();
    void considerWatching();
    void stopWatching(bool idle);
    // Brings the CPU's registers and RAM up to its clock (an idle loop) or
    // stops watching a round: before anything that reaches the CPU.
    void touchCore();
    bool checkAfterInstructions();
    bool stackOverflowed() const;
    void registerLine(InterruptLine *line) { lines_.push_back(line); }
    void unregisterLine(InterruptLine *line);

    std::string unit_;
    ElfImage image_;
    uint32_t hz_;
    avr_t *avr_ = nullptr;
    uint8_t *data_ = nullptr; // the core's data space: registers, I/O, RAM
    EventQueue<uint64_t> events_;
    std::array<std::function<uint8_t()>, 0x100> reads_;
    std::array<std::function<void(uint8_t)>, 0x100> writes_;
    std::vector<InterruptLine *> lines_;
    std::optional<Crash> crash_;
    std::vector<std::string> warnings_;
    uint16_t stackLimit_ = 0;
    uint16_t resetWord_ = 0; // the program's first instruction word (a trap stands there)
    bool countInstructions_ = false;
    uint64_t instructions_ = 0;
    enum class IdleState { Running, Watching, Locked };
    // Calls of runUntilCycle between watches: elsewhere at most, and where
    // an idle loop was found after a watch there failed.
    static constexpr uint32_t kMaxIdleBackoff = 1024;
    static constexpr uint32_t kLikelyPause = 8;
    bool idleLoops_ = false;
    IdleState idle_ = IdleState::Running;
    std::unique_ptr<IdleLoop> idleLoop_;
    uint32_t idleWait_ = 0, idleBackoff_ = 1, likelyWait_ = 0;
    bool watchIsLikely_ = false;
    uint64_t idleRounds_ = 0;
    // Where the instruction loop stops: the next event, lowered when an
    // instruction schedules an earlier one (a USART bit, a timer edge).
    uint64_t stopCycle_ = 0;
    bool inEvent_ = false;
};

} // namespace ronny::emu

#endif
