#include "chip.hpp"

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <map>

#include "sim_avr.h"
#include "sim_core.h"
#include "sim_interrupts.h"
#include "sim_regbit.h"

namespace ronny::emu {

namespace {

// Free RAM is painted with this at reset; the stack's deepest point is the
// lowest address that lost it.
constexpr uint8_t kStackPaint = 0xA5;
constexpr uint64_t kNanosecondsPerSecond = 1000000000u;

std::map<const avr_t *, Chip *> &chipsByCore()
{
    static std::map<const avr_t *, Chip *> chips;
    return chips;
}

// simavr reports a core it stops (bad opcode, write outside RAM) through
// its logger at LOG_ERROR; everything else it says is noise here.
void coreLogger(avr_t *avr, const int level, const char *format, va_list arguments)
{
    if (level > LOG_ERROR || avr == nullptr)
        return;
    char text[400];
    std::vsnprintf(text, sizeof text, format, arguments);
    std::string message(text);
    message.erase(std::remove_if(message.begin(), message.end(),
                                 [](char c) { return c == '\n' || c == '\r' || c == '\x1b'; }),
                  message.end());
    // Colour codes leave "[31m"-like remains once the escape is gone.
    for (const char *code : {"[31m", "[32m", "[0m"}) {
        for (size_t at = message.find(code); at != std::string::npos; at = message.find(code))
            message.erase(at, std::char_traits<char>::length(code));
    }
    const auto found = chipsByCore().find(avr);
    if (found != chipsByCore().end() && message.find("avr_sadly_crashed") == std::string::npos)
        found->second->fail("the CPU core stopped: " + message);
}

avr_regbit_t regbitOf(RegisterBit bit)
{
    avr_regbit_t regbit{};
    regbit.reg = bit.address;
    regbit.bit = static_cast<uint32_t>(bit.bit);
    regbit.mask = bit.address ? 1 : 0;
    return regbit;
}

} // namespace

std::string Crash::describe() const
{
    char text[96];
    std::snprintf(text, sizeof text, " unit crashed after %.6f s, PC 0x%05x: ", sim::seconds(at), pc);
    return unit + text + reason;
}

// ---- InterruptLine ------------------------------------------------------------

InterruptLine::InterruptLine(Chip &chip, uint8_t vector, RegisterBit enable, RegisterBit flag)
    : chip_(chip), vector_(std::make_unique<avr_int_vector_t>()), external_(flag.address == 0)
{
    vector_->vector = vector;
    vector_->enable = regbitOf(enable);
    vector_->raised = regbitOf(flag);
    // Flags in registers are edge-like: the hardware clears them on entry.
    // Requests kept by a peripheral are levels and must be re-checked.
    if (external_)
        chip_.registerLine(this);
}

InterruptLine::~InterruptLine()
{
    if (external_)
        chip_.unregisterLine(this);
}

void InterruptLine::raise()
{
    request_ = true;
    if (avr_regbit_get(chip_.avr(), vector_->enable))
        ++requestsWhileEnabled_;
    avr_raise_interrupt(chip_.avr(), vector_.get());
}

void InterruptLine::clear()
{
    request_ = false;
    avr_clear_interrupt(chip_.avr(), vector_.get());
}

bool InterruptLine::flagged() const
{
    if (external_)
        return request_;
    return avr_regbit_get(chip_.avr(), vector_->raised) != 0;
}

void InterruptLine::setRequest(bool on)
{
    if (on)
        raise();
    else if (vector_->pending || request_)
        clear();
}

void InterruptLine::refresh()
{
    if (vector_->pending || !flagged() || !avr_regbit_get(chip_.avr(), vector_->enable))
        return;
    avr_raise_interrupt(chip_.avr(), vector_.get());
}

// ---- Chip ---------------------------------------------------------------------

Chip::Chip(std::string unit, const ElfImage &image, uint32_t frequencyHz)
    : unit_(std::move(unit)), image_(image), hz_(frequencyHz)
{
    avr_global_logger_set(coreLogger);
    avr_ = avr_make_mcu_by_name(mega::kDeviceName);
    if (avr_ == nullptr)
        throw ImageError("this simavr has no " + std::string(mega::kDeviceName) + " core");
    chipsByCore()[avr_] = this;
    avr_init(avr_);
    avr_->frequency = hz_;
    avr_->vcc = avr_->avcc = avr_->aref = 5000; // millivolts: VCC, AVCC and AREF are tied on the board
    if (image_.flash.size() > mega::kFlashBytes)
        throw ImageError(image_.path + ": " + std::to_string(image_.flash.size()) + " bytes do not fit the flash");
    avr_loadcode(avr_, image_.flash.data(), static_cast<uint32_t>(image_.flash.size()), 0);
    avr_->codeend = image_.codeEnd;
    // The modules of simavr that this emulator replaces hook some registers
    // through per-address IRQs; none of them may act any more.
    for (auto &io : avr_->io)
        io.irq = nullptr;
    stackLimit_ = image_.dataEnd();
    for (unsigned address = stackLimit_; address <= mega::kRamEnd; ++address)
        avr_->data[address] = kStackPaint;
}

Chip::~Chip()
{
    chipsByCore().erase(avr_);
    if (avr_ != nullptr) {
        avr_terminate(avr_);
        std::free(avr_);
    }
}

uint64_t Chip::cycle() const { return avr_->cycle; }

SimTime Chip::timeOfCycle(uint64_t cycle) const
{
    return static_cast<SimTime>(static_cast<unsigned __int128>(cycle) * kNanosecondsPerSecond / hz_);
}

uint64_t Chip::firstCycleAtOrAfter(SimTime time) const
{
    if (time <= 0)
        return 0;
    const auto scaled = static_cast<unsigned __int128>(time) * hz_;
    return static_cast<uint64_t>((scaled + kNanosecondsPerSecond - 1) / kNanosecondsPerSecond);
}

uint8_t &Chip::reg(mega::Address address) { return avr_->data[address]; }
uint8_t Chip::reg(mega::Address address) const { return avr_->data[address]; }
uint32_t Chip::pc() const { return avr_->pc; }
uint16_t Chip::sp() const { return static_cast<uint16_t>(avr_->data[mega::kSpl] | (avr_->data[mega::kSph] << 8)); }
bool Chip::interruptsEnabled() const { return avr_->sreg[S_I] != 0; }

uint8_t Chip::readTrampoline(avr_t *avr, uint16_t address, void *param)
{
    (void)avr;
    return static_cast<Chip *>(param)->reads_[address]();
}

void Chip::writeTrampoline(avr_t *avr, uint16_t address, uint8_t value, void *param)
{
    (void)avr;
    static_cast<Chip *>(param)->writes_[address](value);
}

void Chip::onRead(mega::Address address, std::function<uint8_t()> read)
{
    reads_[address] = std::move(read);
    auto &io = avr_->io[AVR_DATA_TO_IO(address)];
    io.r.c = &Chip::readTrampoline;
    io.r.param = this;
}

void Chip::onWrite(mega::Address address, std::function<void(uint8_t)> write)
{
    writes_[address] = std::move(write);
    auto &io = avr_->io[AVR_DATA_TO_IO(address)];
    io.w.c = &Chip::writeTrampoline;
    io.w.param = this;
}

void Chip::at(uint64_t cycle, std::function<void()> action)
{
    events_.schedule(cycle, std::move(action));
    stopCycle_ = std::min(stopCycle_, cycle);
}

void Chip::unregisterLine(InterruptLine *line)
{
    lines_.erase(std::remove(lines_.begin(), lines_.end(), line), lines_.end());
}

void Chip::warn(const std::string &what)
{
    if (std::find(warnings_.begin(), warnings_.end(), what) == warnings_.end())
        warnings_.push_back(what);
}

void Chip::fail(const std::string &reason)
{
    if (crash_)
        return;
    crash_ = Crash{unit_, reason, avr_->pc, now()};
    avr_->state = cpu_Crashed;
}

bool Chip::checkAfterStep()
{
    if (crash_)
        return false;
    if (avr_->state == cpu_Crashed) {
        fail("the CPU core stopped");
        return false;
    }
    if (avr_->state == cpu_Sleeping && !avr_->sreg[S_I]) {
        fail("SLEEP with interrupts disabled: nothing can wake the chip");
        return false;
    }
    if (avr_->pc >= image_.codeEnd) {
        char text[120];
        std::snprintf(text, sizeof text, "jumped outside the program (code ends at 0x%05x)", image_.codeEnd);
        fail(text);
        return false;
    }
    if (avr_->pc == 0 && avr_->cycle > 0) {
        fail("jumped to the reset vector (a call through a null pointer, or a return into nothing)");
        return false;
    }
    if (sp() < stackLimit_) {
        char text[120];
        std::snprintf(text, sizeof text, "stack overflow: SP 0x%04x is inside .data/.bss (they end at 0x%04x)", sp(),
                      stackLimit_);
        fail(text);
        return false;
    }
    return true;
}

// The instruction loop: one instruction, simavr's own timers (only while a
// module of its own has one), the interrupt dispatch, in the order
// simavr's run loop uses, and the cheap crash checks. It runs without the
// sanitizers' checks and touches nothing but the core's plain data: it
// only moves simavr's (uninstrumented) core along, and instrumenting it
// makes the sanitizer build about three times slower.
__attribute__((no_sanitize("address", "undefined"))) void Chip::runInstructions()
{
    avr_t *const avr = avr_;
    const uint32_t codeEnd = image_.codeEnd;
    const uint16_t limit = stackLimit_;
    uint16_t lowest = lowestSp_;
    uint64_t count = 0;
    while (avr->cycle < stopCycle_ && avr->state == cpu_Running) {
        const avr_flashaddr_t next = avr_run_one(avr);
        ++count;
        if (avr->cycle_timers.timer)
            avr_cycle_timer_process(avr);
        avr->pc = next;
        if (avr->interrupt_state && (avr->state == cpu_Running || avr->state == cpu_Sleeping))
            avr_service_interrupts(avr);
        const uint16_t sp = static_cast<uint16_t>(avr->data[mega::kSpl] | (avr->data[mega::kSph] << 8));
        if (sp < lowest)
            lowest = sp;
        if (avr->pc >= codeEnd || avr->pc == 0 || sp < limit)
            break;
    }
    lowestSp_ = lowest;
    instructions_ += count;
}

void Chip::runUntilCycle(uint64_t target)
{
    while (!crash_ && avr_->cycle < target) {
        stopCycle_ = std::min(target, events_.next());
        while (avr_->cycle < stopCycle_) {
            const bool asleep = avr_->state == cpu_Sleeping && avr_->sreg[S_I];
            if (asleep) {
                avr_->cycle = stopCycle_; // nothing happens until the next event
                break;
            }
            runInstructions();
            const bool unusual =
                avr_->state != cpu_Running || avr_->pc >= image_.codeEnd || avr_->pc == 0 || sp() < stackLimit_;
            if (unusual && !(avr_->state == cpu_Sleeping && avr_->sreg[S_I]) && !checkAfterStep())
                return;
        }
        inEvent_ = true;
        events_.runDue(avr_->cycle);
        inEvent_ = false;
    }
    // A handler that returned without clearing a level-sensitive request
    // (or an enable bit set over a standing flag) asks again.
    for (InterruptLine *line : lines_)
        line->refresh();
}

StackUsage Chip::stackUsage() const
{
    StackUsage usage;
    usage.dataEnd = stackLimit_;
    usage.lowestSp = lowestSp_;
    usage.deepest = static_cast<uint16_t>(mega::kRamEnd + 1);
    for (unsigned address = stackLimit_; address <= mega::kRamEnd; ++address) {
        if (avr_->data[address] != kStackPaint) {
            usage.deepest = static_cast<uint16_t>(address);
            break;
        }
    }
    return usage;
}

} // namespace ronny::emu
