#include "emu/idle_loop.hpp"

#include <algorithm>
#include <cstring>

#include <sim_avr.h>
#include <sim_interrupts.h>

#include "emu/atmega1284p.hpp"

namespace ronny::emu {

namespace {

// The I/O space the peripherals answer in; SPL, SPH and SREG are the CPU's
// own. An address past the RAM is no plain memory either.
bool peripheralAddress(uint32_t address)
{
    if (address > mega::kRamEnd)
        return true;
    return address >= 0x20 && address < mega::kRamStart && address != mega::kSpl && address != mega::kSph &&
           address != mega::kSreg;
}

uint16_t wordAt(const avr_t &avr, uint32_t address)
{
    return static_cast<uint16_t>(avr.flash[address] | (avr.flash[address + 1] << 8));
}

uint16_t pair(const avr_t &avr, int low) { return static_cast<uint16_t>(avr.data[low] | (avr.data[low + 1] << 8)); }

// The data address a load or store through X, Y or Z (1001 00xd dddd yyyy)
// reaches, or none (-1) for the other instructions of that group; true in
// `unknown` for the group's reserved and XMEGA-only forms.
long pointerAddress(const avr_t &avr, uint16_t opcode, bool &unknown)
{
    const uint16_t x = pair(avr, 26), y = pair(avr, 28), z = pair(avr, 30);
    const bool store = opcode & 0x0200;
    switch (opcode & 0xF) {
    case 0x1: return z;     // Z+
    case 0x2: return z - 1; // -Z
    case 0x9: return y;     // Y+
    case 0xA: return y - 1; // -Y
    case 0xC: return x;
    case 0xD: return x;     // X+
    case 0xE: return x - 1; // -X
    case 0xF: return -1;    // PUSH, POP: the stack (its window is checked by SP)
    case 0x4:
    case 0x5:
    case 0x6:
    case 0x7:
        unknown = store; // XCH, LAS, LAC, LAT; the loads are LPM and ELPM (flash)
        return -1;
    default: unknown = true; return -1;
    }
}

} // namespace

bool IdleLoop::keepsToTheCpu(const avr_t &avr) const
{
    // A call or push writes up to three bytes below SP.
    if (pair(avr, mega::kSpl) < stackLow_ + 3u)
        return false;
    const uint16_t opcode = wordAt(avr, avr.pc);
    if ((opcode & 0xF000) == 0xB000) // IN, OUT
        return !peripheralAddress(0x20u + (((opcode >> 5) & 0x30u) | (opcode & 0xFu)));
    if ((opcode & 0xFC00) == 0x9800) // CBI, SBIC, SBI, SBIS
        return false;
    const bool store = opcode & 0x0200;
    uint32_t address = 0;
    if ((opcode & 0xFC0F) == 0x9000) { // LDS, STS
        address = wordAt(avr, avr.pc + 2);
    } else if ((opcode & 0xFC00) == 0x9000) { // LD, ST through X, Y, Z; PUSH, POP; LPM, ELPM
        bool unknown = false;
        const long reached = pointerAddress(avr, opcode, unknown);
        if (unknown)
            return false;
        if (reached < 0)
            return true;
        address = static_cast<uint32_t>(reached);
    } else if ((opcode & 0xD000) == 0x8000) { // LDD, STD (and LD, ST through Y or Z without displacement)
        const uint32_t displacement = ((opcode >> 8) & 0x20u) | ((opcode >> 7) & 0x18u) | (opcode & 0x7u);
        address = ((opcode & 0x8) ? pair(avr, 28) : pair(avr, 30)) + displacement;
    } else {
        // SLEEP, BREAK, WDR, SPM, SPM Z+: they act on more than the CPU.
        return opcode != 0x9588 && opcode != 0x9598 && opcode != 0x95A8 && opcode != 0x95E8 && opcode != 0x95F8;
    }
    return !peripheralAddress(address) && !(store && storesOutside(address));
}

void IdleLoop::snapshot(const avr_t &avr)
{
    registers_.assign(avr.data, avr.data + mega::kRamStart);
    globals_.assign(avr.data + mega::kRamStart, avr.data + dataEnd_);
    stack_.assign(avr.data + stackLow_, avr.data + mega::kRamEnd + 1);
    std::copy(std::begin(avr.sreg), std::end(avr.sreg), sreg_.begin());
    interruptState_ = avr.interrupt_state;
    startPc_ = avr.pc;
    start_ = avr.cycle;
    offsets_.clear();
    pcs_.clear();
}

void IdleLoop::watch(const avr_t &avr, uint16_t dataEnd)
{
    dataEnd_ = std::clamp<uint16_t>(dataEnd, mega::kRamStart, mega::kRamEnd);
    const uint16_t sp = pair(avr, mega::kSpl);
    stackLow_ = static_cast<uint16_t>(std::clamp<int>(sp - kStackWindow, dataEnd_, mega::kRamEnd));
    snapshot(avr);
    rounds_ = 0;
}

bool IdleLoop::sameAsTheStart(const avr_t &avr) const
{
    const uint8_t *now = avr.data;
    return std::memcmp(now, registers_.data(), 0x20) == 0 && now[mega::kSpl] == registers_[mega::kSpl] &&
           now[mega::kSph] == registers_[mega::kSph] && now[mega::kSreg] == registers_[mega::kSreg] &&
           std::equal(std::begin(avr.sreg), std::end(avr.sreg), sreg_.begin()) &&
           avr.interrupt_state == interruptState_ &&
           // std::equal, not memcmp: an image without globals leaves globals_ empty, and
           // memcmp must not be given its null data() even for zero bytes.
           std::equal(globals_.begin(), globals_.end(), now + mega::kRamStart) &&
           std::equal(stack_.begin(), stack_.end(), now + stackLow_);
}

IdleLoop::Verdict IdleLoop::stepped(const avr_t &avr)
{
    if (avr.state != cpu_Running || avr_has_pending_interrupts(const_cast<avr_t *>(&avr)))
        return Verdict::NotIdle;
    offsets_.push_back(static_cast<uint32_t>(avr.cycle - start_));
    pcs_.push_back(avr.pc);
    if (offsets_.size() > kMaxInstructions)
        return Verdict::NotIdle;
    if (avr.pc != startPc_)
        return Verdict::Watching;
    if (sameAsTheStart(avr)) {
        if (knownPcs_.empty())
            knownPcs_.resize((avr.flashend + 1) / 2);
        for (uint32_t pc : pcs_)
            knownPcs_[pc / 2] = true;
        return Verdict::Idle;
    }
    // The first round may leave what came before it behind (a stack slot,
    // a register); the second starts where the first ended.
    if (++rounds_ >= 2)
        return Verdict::NotIdle;
    snapshot(avr);
    return Verdict::Watching;
}

uint64_t IdleLoop::boundaryAtOrAfter(uint64_t cycle) const
{
    const uint64_t period = offsets_.back();
    const uint64_t since = cycle - start_;
    const uint64_t round = since / period, into = since % period;
    if (into == 0)
        return cycle;
    return start_ + round * period + *std::lower_bound(offsets_.begin(), offsets_.end(), into);
}

uint64_t IdleLoop::boundaryBefore(uint64_t cycle) const
{
    const uint64_t period = offsets_.back();
    const uint64_t since = cycle - 1 - start_;
    const uint64_t round = since / period, into = since % period;
    // The largest boundary at or before cycle - 1: the round's start or an
    // instruction's end within it.
    const auto after = std::upper_bound(offsets_.begin(), offsets_.end(), into);
    const uint64_t offset = after == offsets_.begin() ? 0 : *(after - 1);
    return start_ + round * period + offset;
}

uint64_t IdleLoop::roundStartAtOrBefore(uint64_t cycle) const
{
    const uint64_t period = offsets_.back();
    return start_ + (cycle - start_) / period * period;
}

} // namespace ronny::emu
