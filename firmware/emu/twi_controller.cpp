#include "emu/twi_controller.hpp"

#include <algorithm>

#include "emu/atmega1284p.hpp"

namespace ronny::emu {

namespace {
// Data changes this long after SCL falls (the hold time); a START request
// made this soon after another master's START is not noticed yet, so both
// start (the input synchroniser's delay).
constexpr int64_t kHoldCycles = 4;
constexpr int64_t kSyncCycles = 3;
constexpr uint8_t kControlBits =
    (1u << mega::kTwea) | (1u << mega::kTwsta) | (1u << mega::kTwsto) | (1u << mega::kTwen) | (1u << mega::kTwie);
} // namespace

using namespace twi_status;

TwiController::TwiController(std::string name, TwiHost &host, I2cWire &wire)
    : name_(std::move(name)), host_(host), wire_(wire), handle_(wire.attach(this))
{
}

bool TwiController::enabled() const { return bit(mega::kTwen); }

SimTime TwiController::cycles(int64_t count) const
{
    return static_cast<SimTime>((count * 1000000000LL + host_.cpuHz() / 2) / host_.cpuHz());
}

SimTime TwiController::halfPeriodNs() const
{
    const int64_t prescaler = int64_t{1} << (2 * prescalerBits_);
    return cycles(8 + int64_t{twbr} * prescaler);
}

void TwiController::schedule(SimTime at, std::function<void()> action)
{
    host_.scheduleOnBus(at, std::move(action));
}

// ---- CPU side --------------------------------------------------------------

uint8_t TwiController::readTwcr() const
{
    return static_cast<uint8_t>(control_ | (twint_ ? 1u << mega::kTwint : 0u) | (twwc_ ? 1u << mega::kTwwc : 0u));
}

void TwiController::writeTwdr(uint8_t value)
{
    if (twint_) {
        twdr_ = value;
        twwc_ = false;
    } else {
        twwc_ = true; // the datasheet's write collision: TWDR keeps its value
    }
}

void TwiController::writeTwcr(uint8_t value, SimTime cpuNow)
{
    const bool wasEnabled = enabled();
    const bool cleared = (value >> mega::kTwint) & 1;
    control_ = value & kControlBits;
    if (!enabled()) {
        if (wasEnabled)
            schedule(cpuNow, [this, cpuNow] { disable(cpuNow); });
        setInterrupt(false);
        return;
    }
    if (cleared && twint_) {
        twint_ = false;
        status_ = kNoInfo;
    }
    setInterrupt(twint_);
    schedule(cpuNow, [this, cleared, cpuNow] { resume(cpuNow, cleared); });
}

void TwiController::setInterrupt(bool) { host_.twiInterrupt(twint_ && bit(mega::kTwie)); }

void TwiController::setStatus(uint8_t status, SimTime now)
{
    status_ = status;
    reported_ = status;
    twint_ = true;
    if (status == kArbitrationLost || status == kSrArbLostSlaAck || status == kSrArbLostGcallAck ||
        status == kStArbLostSlaAck)
        ++counters_.arbitrationLost;
    if (status == kMtSlaNack || status == kMtDataNack || status == kMrSlaNack)
        ++counters_.nacksReceived;
    if (status == kBusError)
        ++counters_.busErrors;
    setInterrupt(true);
    if (onStatus)
        onStatus(status, now);
}

void TwiController::releaseAll(SimTime now)
{
    pullScl(false, now);
    pullSda(false, now);
}

void TwiController::disable(SimTime now)
{
    if (enabled())
        return; // enabled again meanwhile
    ++clockGeneration_;
    ++startGeneration_;
    role_ = Role::Idle;
    step_ = MasterStep::None;
    pending_ = Pending::Nothing;
    startRequested_ = false;
    clocks_ = 0;
    releaseAll(now);
}

// ---- CPU commands on the bus's clock ---------------------------------------

void TwiController::resume(SimTime now, bool interruptCleared)
{
    if (!enabled() || twint_)
        return; // still suspended: nothing moves until TWINT is cleared
    if (interruptCleared) {
        const Pending pending = pending_;
        pending_ = Pending::Nothing;
        switch (pending) {
        case Pending::MasterNext: resumeMaster(now); return;
        case Pending::SlaveNext: resumeSlave(now); break;
        case Pending::Decision:
            decideAck(now);
            schedule(now + 2 * cycles(kHoldCycles), [this, now] { pullScl(false, now + 2 * cycles(kHoldCycles)); });
            break;
        case Pending::Nothing: break;
        }
    }
    if (role_ == Role::Master)
        return;
    if (bit(mega::kTwsto)) {
        // In a slave role TWSTO sends nothing: it lets go of the lines and
        // returns to the not addressed slave mode (the datasheet's recovery).
        control_ &= static_cast<uint8_t>(~(1u << mega::kTwsto));
        role_ = Role::Ignoring;
        releaseAll(now);
    }
    if (bit(mega::kTwsta)) {
        if (!startRequested_)
            requestStart(now);
        else
            tryStart(now); // it may have waited for TWINT
    } else if (startRequested_) {
        startRequested_ = false;
        ++startGeneration_;
    }
}

void TwiController::resumeMaster(SimTime now)
{
    const SimTime hold = cycles(kHoldCycles);
    if (bit(mega::kTwsto)) {
        step_ = MasterStep::Stop;
        schedule(now + hold, [this, now, hold] { pullSda(true, now + hold); });
    } else if (bit(mega::kTwsta)) {
        step_ = MasterStep::RepeatedStart;
        startConditionSent_ = false;
        schedule(now + hold, [this, now, hold] { pullSda(false, now + hold); });
    } else {
        step_ = MasterStep::Byte;
        if (unit_ == Unit::Address) {
            beginByte(Unit::Address, true, twdr_);
        } else if (transmitter_) {
            beginByte(Unit::Data, true, twdr_);
        } else {
            beginByte(Unit::Data, false, 0);
            masterReceiverAck_ = bit(mega::kTwea);
        }
        if (transmitter_) {
            driveDataBit(now);
            ++counters_.bytesSent;
        }
    }
    masterReleaseWhenReady(now);
}

void TwiController::resumeSlave(SimTime now)
{
    const SimTime hold = cycles(kHoldCycles);
    const bool finished = reported_ == kSrDataNack || reported_ == kSrGcallDataNack || reported_ == kStDataNack ||
                          reported_ == kStLastDataAck;
    if (role_ == Role::Slave && !finished && !bit(mega::kTwsto)) {
        if (transmitter_) {
            beginByte(Unit::Data, true, twdr_);
            slaveLastByte_ = !bit(mega::kTwea);
            driveDataBit(now);
        } else {
            beginByte(Unit::Data, false, 0);
        }
    } else if (role_ == Role::Slave) {
        role_ = Role::Ignoring;
        pullSda(false, now);
    }
    // The data bit (if any) is on SDA before the clock goes on.
    schedule(now + 2 * hold, [this, now, hold] { pullScl(false, now + 2 * hold); });
}

// ---- master ------------------------------------------------------------------

void TwiController::requestStart(SimTime now)
{
    startRequested_ = true;
    ++startGeneration_;
    tryStart(now);
}

void TwiController::tryStart(SimTime now)
{
    // While TWINT is set the TWI does nothing: the request waits for the
    // software to clear it (resume() asks again then).
    if (!startRequested_ || !enabled() || role_ == Role::Master || twint_)
        return;
    if (busBusy_ && now - busBusySince_ >= cycles(kSyncCycles))
        return; // onStop tries again
    if (!busBusy_ && now < busFreeAt_) {
        const uint64_t generation = startGeneration_;
        schedule(busFreeAt_, [this, generation, at = busFreeAt_] {
            if (generation == startGeneration_)
                tryStart(at);
        });
        return;
    }
    startRequested_ = false;
    role_ = Role::Master;
    step_ = MasterStep::Start;
    unit_ = Unit::Address;
    clocks_ = 0;
    ++counters_.starts;
    pullSda(true, now); // SDA falls while SCL is high: START
    const uint64_t generation = ++clockGeneration_;
    const SimTime at = now + halfPeriodNs();
    schedule(at, [this, generation, at] {
        if (generation == clockGeneration_ && role_ == Role::Master && step_ == MasterStep::Start)
            pullScl(true, at);
    });
}

void TwiController::masterLowPhase(SimTime now)
{
    lowSince_ = now;
    pullScl(true, now);
    const uint64_t generation = ++clockGeneration_;
    const SimTime at = now + halfPeriodNs();
    schedule(at, [this, generation, at] { masterLowElapsed(generation, at); });
}

void TwiController::masterLowElapsed(uint64_t generation, SimTime now)
{
    if (generation != clockGeneration_ || role_ != Role::Master)
        return;
    if (pending_ == Pending::MasterNext || step_ == MasterStep::Start)
        return; // waiting for the software
    pullScl(false, now);
}

void TwiController::masterReleaseWhenReady(SimTime now)
{
    const SimTime at = std::max(lowSince_ + halfPeriodNs(), now + halfPeriodNs() / 2);
    const uint64_t generation = clockGeneration_;
    schedule(at, [this, generation, at] {
        if (generation == clockGeneration_ && role_ == Role::Master)
            pullScl(false, at);
    });
}

void TwiController::masterHighElapsed(uint64_t generation, SimTime now)
{
    if (generation != clockGeneration_ || role_ != Role::Master)
        return;
    switch (step_) {
    case MasterStep::Byte: pullScl(true, now); return;
    case MasterStep::Stop:
        pullSda(false, now); // SDA rises while SCL is high: STOP (onStop finishes it)
        if (role_ == Role::Master && step_ == MasterStep::Stop && !wire_.sda())
            loseArbitration(now); // another master holds SDA: our STOP did not happen
        return;
    case MasterStep::RepeatedStart:
        if (!startConditionSent_) {
            startConditionSent_ = true;
            pullSda(true, now);
            const uint64_t next = ++clockGeneration_;
            const SimTime at = now + halfPeriodNs();
            schedule(at, [this, next, at] { masterHighElapsed(next, at); });
        } else {
            pullScl(true, now);
        }
        return;
    case MasterStep::None:
    case MasterStep::Start: return;
    }
}

void TwiController::loseArbitration(SimTime now)
{
    ++clockGeneration_;
    ++dataGeneration_;
    pullSda(false, now);
    pullScl(false, now);
    const bool inAddress = unit_ == Unit::Address && step_ == MasterStep::Byte;
    step_ = MasterStep::None;
    if (inAddress) {
        // Go on receiving the address: the winner may be calling us.
        role_ = Role::Slave;
        transmitter_ = false;
        lostInAddress_ = true;
    } else {
        role_ = Role::Ignoring;
        pending_ = Pending::Nothing;
        setStatus(kArbitrationLost, now);
    }
}

void TwiController::finishMasterByte(SimTime now)
{
    uint8_t status;
    if (unit_ == Unit::Address) {
        readDirection_ = shiftOut_ & 1;
        status = readDirection_ ? (ackSeen_ ? kMrSlaAck : kMrSlaNack) : (ackSeen_ ? kMtSlaAck : kMtSlaNack);
        unit_ = Unit::Data;
        transmitter_ = !readDirection_;
    } else if (transmitter_) {
        status = ackSeen_ ? kMtDataAck : kMtDataNack;
    } else {
        twdr_ = shiftIn_;
        status = masterReceiverAck_ ? kMrDataAck : kMrDataNack;
    }
    clocks_ = 0;
    pending_ = Pending::MasterNext;
    setStatus(status, now);
}

void TwiController::masterStopDone(SimTime now)
{
    ++clockGeneration_;
    step_ = MasterStep::None;
    role_ = Role::Idle;
    control_ &= static_cast<uint8_t>(~(1u << mega::kTwsto));
    releaseAll(now);
    if (bit(mega::kTwsta) && !twint_)
        requestStart(now);
}

// ---- the lines ---------------------------------------------------------------

void TwiController::linesChanged(SimTime now, bool sclBefore, bool sdaBefore)
{
    if (!enabled())
        return;
    const bool scl = wire_.scl(), sda = wire_.sda();
    if (sclBefore != scl) {
        if (scl)
            onSclRise(now);
        else
            onSclFall(now);
    }
    if (sdaBefore != sda && scl && sclBefore) {
        if (sda)
            onStop(now);
        else
            onStart(now);
    }
}

void TwiController::beginByte(Unit unit, bool transmitter, uint8_t value)
{
    unit_ = unit;
    transmitter_ = transmitter;
    shiftOut_ = value;
    shiftIn_ = 0;
    clocks_ = 0;
    ackDriven_ = false;
    ackSeen_ = false;
    ++dataGeneration_;
}

void TwiController::driveDataBit(SimTime now)
{
    const bool one = (shiftOut_ >> (7 - clocks_)) & 1;
    const uint64_t generation = dataGeneration_;
    const SimTime at = now + cycles(kHoldCycles);
    schedule(at, [this, generation, one, at] {
        if (generation == dataGeneration_)
            pullSda(!one, at);
    });
}

void TwiController::onStart(SimTime now)
{
    if (!busBusy_)
        busBusySince_ = now;
    busBusy_ = true;
    if (role_ == Role::Master) {
        if (step_ == MasterStep::Start || step_ == MasterStep::RepeatedStart)
            return; // our own
        if (midByte()) {
            ++clockGeneration_;
            role_ = Role::Idle;
            step_ = MasterStep::None;
            releaseAll(now);
            setStatus(kBusError, now);
        }
        return;
    }
    if (role_ == Role::Slave && unit_ == Unit::Data) {
        if (midByte()) {
            releaseAll(now);
            setStatus(kBusError, now);
        } else if (!transmitter_) {
            setStatus(kSrStop, now); // repeated START while addressed
        }
    }
    // Every other TWI listens to the address that follows.
    role_ = Role::Slave;
    beginByte(Unit::Address, false, 0);
    generalCall_ = false;
    lostInAddress_ = false;
}

void TwiController::onStop(SimTime now)
{
    busBusy_ = false;
    busFreeAt_ = now + halfPeriodNs();
    if (role_ == Role::Master) {
        if (step_ == MasterStep::Stop) {
            masterStopDone(now);
        } else {
            // Someone else's STOP in the middle of our transfer.
            ++clockGeneration_;
            step_ = MasterStep::None;
            role_ = Role::Idle;
            releaseAll(now);
            setStatus(kBusError, now);
        }
    } else {
        if (role_ == Role::Slave && unit_ == Unit::Data) {
            if (midByte()) {
                releaseAll(now);
                setStatus(kBusError, now);
            } else if (!transmitter_) {
                setStatus(kSrStop, now);
            }
        }
        role_ = Role::Idle;
    }
    if (startRequested_) {
        const uint64_t generation = startGeneration_;
        schedule(busFreeAt_, [this, generation, at = busFreeAt_] {
            if (generation == startGeneration_)
                tryStart(at);
        });
    }
}

void TwiController::onSclRise(SimTime now)
{
    const bool master = role_ == Role::Master;
    if ((master && step_ == MasterStep::Byte) || role_ == Role::Slave) {
        const bool level = wire_.sda();
        if (clocks_ < 8) {
            shiftIn_ = static_cast<uint8_t>((shiftIn_ << 1) | (level ? 1 : 0));
            const bool sentOne = transmitter_ && ((shiftOut_ >> (7 - clocks_)) & 1);
            ++clocks_;
            if (master && sentOne && !level) {
                loseArbitration(now);
                return;
            }
        } else if (clocks_ == 8) {
            ackSeen_ = !level;
            ++clocks_;
        }
    }
    if (role_ == Role::Master) {
        const uint64_t generation = ++clockGeneration_;
        const SimTime at = now + halfPeriodNs();
        schedule(at, [this, generation, at] { masterHighElapsed(generation, at); });
    }
}

void TwiController::onSclFall(SimTime now)
{
    if (role_ == Role::Master) {
        masterLowPhase(now); // also when another master pulled it: clock synchronisation
        const bool startDone =
            step_ == MasterStep::Start || (step_ == MasterStep::RepeatedStart && startConditionSent_);
        if (startDone) {
            const bool repeated = step_ == MasterStep::RepeatedStart;
            step_ = MasterStep::None;
            unit_ = Unit::Address;
            clocks_ = 0;
            pending_ = Pending::MasterNext;
            setStatus(repeated ? kRepeatedStart : kStart, now);
            return;
        }
        if (step_ != MasterStep::Byte)
            return;
    } else if (role_ != Role::Slave) {
        return;
    }
    if (clocks_ == 0)
        return;
    const SimTime hold = cycles(kHoldCycles);
    if (clocks_ < 8) {
        if (transmitter_)
            driveDataBit(now);
        return;
    }
    if (clocks_ == 8) {
        if (transmitter_) {
            const uint64_t generation = dataGeneration_;
            schedule(now + hold, [this, generation, at = now + hold] {
                if (generation == dataGeneration_)
                    pullSda(false, at); // the receiver acknowledges
            });
        } else {
            decideAck(now);
        }
        return;
    }
    // The acknowledge clock is over: the byte is complete.
    const bool acknowledged = ackDriven_;
    if (ackDriven_) {
        ackDriven_ = false;
        schedule(now + hold, [this, at = now + hold] { pullSda(false, at); });
    }
    if (role_ == Role::Master)
        finishMasterByte(now);
    else
        finishSlaveByte(now, acknowledged);
}

// ---- slave -------------------------------------------------------------------

bool TwiController::addressMatches(uint8_t addressByte) const
{
    const uint8_t address = addressByte >> 1, own = twar >> 1, mask = twamr >> 1;
    return ((address ^ own) & static_cast<uint8_t>(~mask) & 0x7F) == 0;
}

void TwiController::decideAck(SimTime now)
{
    if (twint_) {
        // The software has not taken the previous status yet: hold the
        // clock until it has (the master waits).
        pending_ = Pending::Decision;
        pullScl(true, now);
        return;
    }
    bool ack;
    if (unit_ == Unit::Address) {
        readDirection_ = shiftIn_ & 1;
        generalCall_ = (shiftIn_ >> 1) == 0;
        const bool callsUs = generalCall_ ? (!readDirection_ && (twar & (1u << mega::kTwgce)))
                                          : addressMatches(shiftIn_);
        ack = callsUs && bit(mega::kTwea);
        if (!ack) {
            role_ = Role::Ignoring;
            if (lostInAddress_) {
                lostInAddress_ = false;
                setStatus(kArbitrationLost, now);
            }
            return;
        }
    } else if (role_ == Role::Master) {
        ack = masterReceiverAck_;
    } else {
        ack = bit(mega::kTwea);
    }
    ackDriven_ = ack;
    if (ack) {
        const uint64_t generation = dataGeneration_;
        schedule(now + cycles(kHoldCycles), [this, generation, at = now + cycles(kHoldCycles)] {
            if (generation == dataGeneration_)
                pullSda(true, at);
        });
    }
}

void TwiController::finishSlaveByte(SimTime now, bool acknowledged)
{
    uint8_t status;
    if (unit_ == Unit::Address) {
        const bool lost = lostInAddress_;
        lostInAddress_ = false;
        if (readDirection_)
            status = lost ? kStArbLostSlaAck : kStSlaAck;
        else if (generalCall_)
            status = lost ? kSrArbLostGcallAck : kSrGcallAck;
        else
            status = lost ? kSrArbLostSlaAck : kSrSlaAck;
        unit_ = Unit::Data;
        transmitter_ = readDirection_;
    } else if (!transmitter_) {
        twdr_ = shiftIn_;
        status = generalCall_ ? (acknowledged ? kSrGcallDataAck : kSrGcallDataNack)
                              : (acknowledged ? kSrDataAck : kSrDataNack);
    } else {
        status = !ackSeen_ ? kStDataNack : (slaveLastByte_ ? kStLastDataAck : kStDataAck);
    }
    clocks_ = 0;
    pending_ = Pending::SlaveNext;
    pullScl(true, now); // clock stretching until the software answers
    setStatus(status, now);
}

} // namespace ronny::emu
