#include "emu/chip.hpp"

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <limits>
#include <map>

#include <sim_avr.h>
#include <sim_core.h>
#include <sim_interrupts.h>
#include <sim_regbit.h>

#include "emu/idle_loop.hpp"

namespace ronny::emu {

namespace {

// Free RAM is painted with this at reset; the stack's deepest point is the
// lowest address that lost it.
constexpr uint8_t kStackPaint = 0xA5;
constexpr uint64_t kNanosecondsPerSecond = 1000000000u;
// An opcode simavr's core refuses as invalid (a reserved one): it reports
// it through its log and the chip stops at once, at that PC. It fills the
// flash past the program and the reset vector (see installTraps()).
constexpr uint16_t kTrapOpcode = 0x0001;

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
        found->second->coreStopped(message);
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
    if (avr_regbit_get(chip_.avr_, vector_->enable)) {
        ++requestsWhileEnabled_;
        chip_.touchCore(); // the request reaches the CPU
    }
    avr_raise_interrupt(chip_.avr_, vector_.get());
}

void InterruptLine::clear()
{
    request_ = false;
    if (vector_->pending)
        chip_.touchCore();
    avr_clear_interrupt(chip_.avr_, vector_.get());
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
    if (!flagged() || vector_->pending || !avr_regbit_get(chip_.avr_, vector_->enable))
        return;
    chip_.touchCore();
    avr_raise_interrupt(chip_.avr_, vector_.get());
}

// ---- Chip ---------------------------------------------------------------------

Chip::Chip(std::string unit, const ElfImage &image, uint32_t frequencyHz)
    : unit_(std::move(unit)), image_(image), hz_(frequencyHz), idleLoop_(std::make_unique<IdleLoop>())
{
    avr_global_logger_set(coreLogger);
    avr_ = avr_make_mcu_by_name(mega::kDeviceName);
    if (avr_ == nullptr)
        throw ImageError("this simavr has no " + std::string(mega::kDeviceName) + " core");
    chipsByCore()[avr_] = this;
    avr_init(avr_);
    data_ = avr_->data;
    avr_->frequency = hz_;
    avr_->vcc = avr_->avcc = avr_->aref = 5000; // millivolts: VCC, AVCC and AREF are tied on the board
    if (image_.flash.size() > mega::kFlashBytes)
        throw ImageError(image_.path + ": " + std::to_string(image_.flash.size()) + " bytes do not fit the flash");
    avr_loadcode(avr_, image_.flash.data(), static_cast<uint32_t>(image_.flash.size()), 0);
    avr_->codeend = image_.codeEnd;
    installTraps();
    // The modules of simavr that this emulator replaces hook some registers
    // through per-address IRQs; none of them may act any more.
    for (auto &io : avr_->io)
        io.irq = nullptr;
    stackLimit_ = std::clamp(image_.dataEnd(), mega::kRamStart, mega::kRamEnd);
    for (unsigned address = stackLimit_; address <= mega::kRamEnd; ++address)
        avr_->data[address] = kStackPaint;
}

// simavr's core runs many instructions in one call (runInstructions()), so
// two crashes that must be caught at the instruction are caught by the
// flash itself: the words past the program and the reset vector hold an
// opcode the core refuses. A jump out of the program, or back to address 0
// (a call through a null pointer, an interrupt without a handler), stops
// the core right there; coreStopped() names it. The reset vector's own
// instruction runs once, at power-on (runPowerOnInstruction()). The price:
// a program that reads its own reset vector or the erased flash with LPM
// reads the trap there instead of 0xFF (no robot image does).
void Chip::installTraps()
{
    const auto writeWord = [this](uint32_t address, uint16_t word) {
        avr_->flash[address] = static_cast<uint8_t>(word & 0xFF);
        avr_->flash[address + 1] = static_cast<uint8_t>(word >> 8);
    };
    for (uint32_t address = (image_.codeEnd + 1) & ~1u; address + 1 <= avr_->flashend; address += 2)
        writeWord(address, kTrapOpcode);
    resetWord_ = static_cast<uint16_t>(avr_->flash[0] | (avr_->flash[1] << 8));
    writeWord(0, kTrapOpcode);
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

// Whole seconds apart from the rest, so that every product fits 64 bits
// (this runs for every chip at every slice: no 128-bit division).
uint64_t Chip::firstCycleAtOrAfter(SimTime time) const
{
    if (time <= 0)
        return 0;
    const auto nanoseconds = static_cast<uint64_t>(time);
    const uint64_t seconds = nanoseconds / kNanosecondsPerSecond, rest = nanoseconds % kNanosecondsPerSecond;
    return seconds * hz_ + (rest * hz_ + kNanosecondsPerSecond - 1) / kNanosecondsPerSecond;
}

uint32_t Chip::pc() const { return avr_->pc; }
uint16_t Chip::sp() const { return static_cast<uint16_t>(avr_->data[mega::kSpl] | (avr_->data[mega::kSph] << 8)); }
bool Chip::interruptsEnabled() const { return avr_->sreg[S_I] != 0; }
bool Chip::asleep() const { return avr_->state == cpu_Sleeping && avr_->sreg[S_I]; }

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
    if (cycle < stopCycle_) {
        stopCycle_ = cycle;
        // Inside an instruction: the core's own loop must stop there too
        // (it goes on while its budget exceeds the instruction's cycles).
        const uint64_t budget = cycle > avr_->cycle ? cycle - avr_->cycle : 0;
        avr_->run_cycle_count = std::min<uint64_t>(avr_->run_cycle_count, budget);
    }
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
    touchCore(); // the report's PC is the CPU's own
    crash_ = Crash{unit_, reason, avr_->pc, now()};
    avr_->state = cpu_Crashed;
}

void Chip::coreStopped(const std::string &message)
{
    char text[120];
    if (avr_->pc >= image_.codeEnd) {
        std::snprintf(text, sizeof text, "jumped outside the program (code ends at 0x%05x)", image_.codeEnd);
        fail(text);
    } else if (avr_->pc == 0) {
        fail("jumped to the reset vector (a call through a null pointer, or a return into nothing)");
    } else {
        fail("the CPU core stopped: " + message);
    }
}

// The stack ran into .data/.bss: the stack pointer is there now, or a push
// went there meanwhile (the lowest byte of the paint, just above .bss, is
// written only by a push that leaves SP below it).
bool Chip::stackOverflowed() const { return sp() < stackLimit_ || avr_->data[stackLimit_] != kStackPaint; }

// After the instruction loop stopped for something else than its budget:
// false (and the crash report) when the chip cannot go on.
bool Chip::checkAfterInstructions()
{
    if (crash_)
        return false;
    if (avr_->state == cpu_Sleeping && !avr_->sreg[S_I]) {
        fail("SLEEP with interrupts disabled: nothing can wake the chip");
        return false;
    }
    if (avr_->state != cpu_Running && avr_->state != cpu_Sleeping) {
        coreStopped("it left the running state");
        return false;
    }
    return true;
}

// The reset vector holds a trap (installTraps()): its own instruction runs
// from a copy, once.
void Chip::runPowerOnInstruction()
{
    const uint16_t trap = static_cast<uint16_t>(avr_->flash[0] | (avr_->flash[1] << 8));
    avr_->flash[0] = static_cast<uint8_t>(resetWord_ & 0xFF);
    avr_->flash[1] = static_cast<uint8_t>(resetWord_ >> 8);
    avr_->run_cycle_count = 1;
    avr_->pc = avr_run_one(avr_);
    avr_->flash[0] = static_cast<uint8_t>(trap & 0xFF);
    avr_->flash[1] = static_cast<uint8_t>(trap >> 8);
    if (countInstructions_)
        ++instructions_;
}

// The instruction loop, in the order simavr's own run loop uses: the
// instructions, simavr's own timers (only while a module of its own has
// one), the interrupt dispatch. simavr's core runs instructions by itself
// while its budget (run_cycle_count) lasts, no interrupt is due and the CPU
// runs, so one call covers many instructions; counting them, or a timer of
// simavr's, makes it one instruction per call. Crashes that must be caught
// at the instruction stop the core by themselves (installTraps()); the
// stack is checked when the loop stops. It runs without the sanitizers'
// checks: it only moves simavr's (uninstrumented) core along, and
// instrumenting it makes the sanitizer build about three times slower.
__attribute__((no_sanitize("address", "undefined"))) void Chip::runInstructions()
{
    avr_t *const avr = avr_;
    if (avr->pc == 0 && avr->cycle == 0)
        runPowerOnInstruction();
    uint64_t calls = 0;
    while (avr->cycle < stopCycle_) {
        const bool oneByOne = countInstructions_ || avr->cycle_timers.timer != nullptr;
        avr->run_cycle_count = oneByOne ? 1 : stopCycle_ - avr->cycle;
        const avr_flashaddr_t next = avr_run_one(avr);
        ++calls;
        if (avr->cycle_timers.timer)
            avr_cycle_timer_process(avr);
        if (avr->state == cpu_Crashed)
            break; // the PC stays where the core stopped
        avr->pc = next;
        if (avr->interrupt_state && (avr->state == cpu_Running || avr->state == cpu_Sleeping))
            avr_service_interrupts(avr);
        if (avr->state != cpu_Running)
            break;
    }
    if (countInstructions_)
        instructions_ += calls;
}

// ---- Idle loops (idle_loop.hpp) ------------------------------------------------
//
// Watching: the CPU steps one instruction at a time while IdleLoop judges
// the round. Locked: the CPU's registers and RAM stay as at the start of a
// round while the cycle moves on from boundary to boundary of the rounds;
// whatever would reach the CPU (an enabled interrupt request, a crash
// report, the owner's settle()) first runs it from the last round's start
// to that boundary, which leaves it as running it all along would have.

// Watches one round from here, when the chip may lock at all and nothing
// but the CPU could act in it.
// Where an idle loop was found before, at once (unless such a watch just
// failed); elsewhere now and then, less often while the chip keeps working.
void Chip::considerWatching()
{
    if (!idleLoops_ || idle_ != IdleState::Running)
        return;
    idleWait_ -= idleWait_ > 0 ? 1 : 0;
    likelyWait_ -= likelyWait_ > 0 ? 1 : 0;
    if (avr_->state != cpu_Running || avr_->cycle_timers.timer || avr_has_pending_interrupts(avr_))
        return;
    watchIsLikely_ = likelyWait_ == 0 && idleLoop_->knownIdlePc(avr_->pc);
    if (!watchIsLikely_ && idleWait_ > 0)
        return;
    idleLoop_->watch(*avr_, stackLimit_);
    idle_ = IdleState::Watching;
}

void Chip::stopWatching(bool idle)
{
    if (idle) {
        idle_ = IdleState::Locked;
        ++idleRounds_;
        return;
    }
    idle_ = IdleState::Running;
    if (watchIsLikely_) {
        likelyWait_ = kLikelyPause;
        return;
    }
    idleBackoff_ = std::min<uint32_t>(idleBackoff_ * 2, kMaxIdleBackoff);
    idleWait_ = idleBackoff_;
}

void Chip::touchCore()
{
    if (idle_ == IdleState::Watching) {
        stopWatching(false);
    } else if (idle_ == IdleState::Locked) {
        const uint64_t boundary = avr_->cycle;
        avr_->cycle = idleLoop_->roundStartAtOrBefore(boundary);
        idle_ = IdleState::Running;
        stopCycle_ = boundary;
        runInstructions();
        if (avr_->cycle != boundary) {
            char text[120];
            std::snprintf(text, sizeof text, "the idle loop ran to cycle %llu instead of %llu (an emulator fault)",
                          static_cast<unsigned long long>(avr_->cycle), static_cast<unsigned long long>(boundary));
            fail(text);
        }
    }
}

void Chip::settle() { touchCore(); }

// runUntilCycle(target) does nothing for a target the chip has reached,
// and runs an event at cycle c once the CPU stops at or past it: asleep,
// the CPU stops at the target itself, so from a target of c on; in an idle
// loop at the first boundary at or after the target, so from a target just
// past the boundary before c. A target of t is the first cycle at or after
// every moment after timeOfCycle(t - 1).
SimTime Chip::nextWakeTime() const
{
    const uint64_t event = events_.next();
    if (event == EventQueue<uint64_t>::kNever)
        return std::numeric_limits<SimTime>::max();
    const uint64_t now = avr_->cycle;
    uint64_t firstTarget = now + 1;
    if (event > now)
        firstTarget = idle_ == IdleState::Locked ? idleLoop_->boundaryBefore(event) + 1 : event;
    return timeOfCycle(firstTarget - 1) + 1;
}

// The watched round, instruction by instruction.
__attribute__((no_sanitize("address", "undefined"))) void Chip::runWatchedInstructions()
{
    avr_t *const avr = avr_;
    while (avr->cycle < stopCycle_ && idle_ == IdleState::Watching) {
        if (!idleLoop_->keepsToTheCpu(*avr) || avr->cycle_timers.timer) {
            stopWatching(false);
            return;
        }
        avr->run_cycle_count = 1;
        const avr_flashaddr_t next = avr_run_one(avr);
        if (avr->state == cpu_Crashed)
            return;
        avr->pc = next;
        if (avr->interrupt_state && (avr->state == cpu_Running || avr->state == cpu_Sleeping))
            avr_service_interrupts(avr);
        const IdleLoop::Verdict verdict = idleLoop_->stepped(*avr);
        if (verdict != IdleLoop::Verdict::Watching) {
            stopWatching(verdict == IdleLoop::Verdict::Idle);
            return;
        }
    }
}

void Chip::runUntilCycle(uint64_t target)
{
    while (!crash_ && avr_->cycle < target) {
        stopCycle_ = std::min(target, events_.next());
        while (avr_->cycle < stopCycle_) {
            if (idle_ == IdleState::Locked) {
                avr_->cycle = idleLoop_->boundaryAtOrAfter(stopCycle_); // the loop, in no time
                break;
            }
            if (asleep()) {
                avr_->cycle = stopCycle_; // nothing happens until the next event
                break;
            }
            if (idle_ == IdleState::Watching)
                runWatchedInstructions();
            else
                runInstructions();
            if (avr_->state != cpu_Running && !checkAfterInstructions())
                return;
            if (stackOverflowed()) {
                char text[120];
                std::snprintf(text, sizeof text, "stack overflow: the stack reached .data/.bss (they end at 0x%04x), SP 0x%04x",
                              stackLimit_, sp());
                fail(text);
                return;
            }
        }
        inEvent_ = true;
        events_.runDue(avr_->cycle);
        inEvent_ = false;
    }
    // A handler that returned without clearing a level-sensitive request
    // (or an enable bit set over a standing flag) asks again.
    for (InterruptLine *line : lines_)
        line->refresh();
    if (!crash_)
        considerWatching();
}

StackUsage Chip::stackUsage() const
{
    StackUsage usage;
    usage.dataEnd = stackLimit_;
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
