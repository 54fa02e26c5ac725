// A stretch of a chip's program that the CPU goes round without any effect
// but the cycles it takes: a main loop that polls RAM which only an
// interrupt changes (the robot's images wait so; they do not SLEEP). Found
// by watching the CPU go once round it: every instruction keeps to the
// registers, the stack pointer, SREG and RAM (none reaches the I/O space,
// where the peripherals answer), no interrupt is pending, and the round
// ends where it began with every register, SREG, SP and byte of RAM as it
// was. Going round again from there can only do the same, so until an
// event or another chip touches it, the chip's state at any later cycle is
// known without running it (Chip::runUntilCycle).
//
// RAM is compared where a round can write it: .data/.bss, and the stack
// from kStackWindow bytes below SP at the start; a round that goes deeper
// or stores into the free RAM between is not idle.
#ifndef RONNY_EMU_IDLE_LOOP_HPP
#define RONNY_EMU_IDLE_LOOP_HPP

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

struct avr_t;

namespace ronny::emu {

class IdleLoop {
public:
    // Longer rounds are not waiting but working.
    static constexpr std::size_t kMaxInstructions = 512;
    static constexpr uint16_t kStackWindow = 256;

    // Starts a round from the CPU's state now (it keeps a copy of what a
    // round may write); `dataEnd` is the first address after .data/.bss.
    void watch(const avr_t &avr, uint16_t dataEnd);
    // Whether the instruction at the PC keeps to what the copy holds and
    // away from the I/O space (and is no SLEEP, SPM, WDR or BREAK): only
    // such a round can be idle.
    bool keepsToTheCpu(const avr_t &avr) const;
    enum class Verdict { Watching, Idle, NotIdle };
    // After each instruction of the round.
    Verdict stepped(const avr_t &avr);

    // Whether an idle round found before went through this PC: a CPU
    // there is likely back in its idle loop.
    bool knownIdlePc(uint32_t pc) const { return pc / 2 < knownPcs_.size() && knownPcs_[pc / 2]; }

    // Once idle: the first instruction boundary at or after `cycle`, and the
    // last start of a round at or before it.
    uint64_t boundaryAtOrAfter(uint64_t cycle) const;
    // The last boundary before `cycle` (which must be past the round's start).
    uint64_t boundaryBefore(uint64_t cycle) const;
    uint64_t roundStartAtOrBefore(uint64_t cycle) const;

private:
    bool sameAsTheStart(const avr_t &avr) const;
    void snapshot(const avr_t &avr);
    bool storesOutside(uint32_t address) const { return address >= dataEnd_ && address < stackLow_; }

    uint16_t dataEnd_ = 0, stackLow_ = 0;
    std::vector<uint8_t> registers_, globals_, stack_; // at the start: r0-r31 and I/O, .data/.bss, the stack window
    std::array<uint8_t, 8> sreg_{};
    int interruptState_ = 0;
    uint32_t startPc_ = 0;
    uint64_t start_ = 0;            // the cycle the round started at
    std::vector<uint32_t> offsets_; // cycles from the start to each instruction's end
    std::vector<uint32_t> pcs_;     // the round's instructions
    std::vector<bool> knownPcs_;    // by flash word: in an idle round found before
    int rounds_ = 0;
};

} // namespace ronny::emu

#endif
