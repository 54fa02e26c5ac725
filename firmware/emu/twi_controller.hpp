// One ATmega1284P two-wire interface (TWI) as the datasheet's chapter on it
// describes the hardware: the registers TWBR, TWSR, TWAR, TWDR, TWCR and
// TWAMR on the CPU side, and on the bus side a device that drives SCL and
// SDA bit by bit, at the clock TWBR and the prescaler give, with:
// - START, repeated START and STOP conditions, bus-busy tracking (a START
//   waits for the STOP and the bus-free time);
// - clock synchronisation (wired-AND SCL: the longest low and the shortest
//   high period win) and clock stretching (SCL held low while TWINT is set
//   and the device takes part in the transfer);
// - arbitration bit by bit on the address and data bytes: a master that
//   sends a 1 and reads a 0 loses, stops driving and goes on listening as a
//   slave, so it can still be addressed by the winner (0x68/0x78/0xB0);
// - slave address matching with TWAMR, the general call (TWGCE), ACK/NACK
//   by TWEA, the four modes (master transmitter/receiver, slave
//   receiver/transmitter) and their status codes, the slave's STOP or
//   repeated START status 0xA0, and the bus error 0x00.
//
// Not modelled: the noise filter and spike suppression of the pins, and the
// exact split of the SCL period between its high and low halves (both halves
// are taken as 8 + TWBR * 4^TWPS CPU cycles, so the period is the
// datasheet's 16 + 2 * TWBR * 4^TWPS).
//
// Time: the controller lives in the bus's time; CPU register writes take
// effect on the bus at the time the host passes (the CPU's own clock).
#ifndef RONNY_EMU_TWI_CONTROLLER_HPP
#define RONNY_EMU_TWI_CONTROLLER_HPP

#include <cstdint>
#include <functional>
#include <string>

#include "emu/i2c_wire.hpp"

namespace ronny::emu {

// What a TWI needs from the chip around it.
class TwiHost {
public:
    virtual ~TwiHost() = default;
    virtual uint32_t cpuHz() const = 0;
    // Runs `action` on the bus's clock at `at` (never before the bus's now).
    virtual void scheduleOnBus(SimTime at, std::function<void()> action) = 0;
    // TWINT and TWIE together: the TWI interrupt request line.
    virtual void twiInterrupt(bool requested) = 0;
};

// Status codes (TWSR with the prescaler bits masked), datasheet names.
namespace twi_status {
constexpr uint8_t kBusError = 0x00;
constexpr uint8_t kStart = 0x08, kRepeatedStart = 0x10;
constexpr uint8_t kMtSlaAck = 0x18, kMtSlaNack = 0x20, kMtDataAck = 0x28, kMtDataNack = 0x30;
constexpr uint8_t kArbitrationLost = 0x38;
constexpr uint8_t kMrSlaAck = 0x40, kMrSlaNack = 0x48, kMrDataAck = 0x50, kMrDataNack = 0x58;
constexpr uint8_t kSrSlaAck = 0x60, kSrArbLostSlaAck = 0x68, kSrGcallAck = 0x70, kSrArbLostGcallAck = 0x78;
constexpr uint8_t kSrDataAck = 0x80, kSrDataNack = 0x88, kSrGcallDataAck = 0x90, kSrGcallDataNack = 0x98;
constexpr uint8_t kSrStop = 0xA0;
constexpr uint8_t kStSlaAck = 0xA8, kStArbLostSlaAck = 0xB0, kStDataAck = 0xB8, kStDataNack = 0xC0,
                  kStLastDataAck = 0xC8;
constexpr uint8_t kNoInfo = 0xF8;
} // namespace twi_status

struct TwiCounters {
    uint32_t starts = 0;            // START and repeated START conditions this TWI sent
    uint32_t arbitrationLost = 0;   // 0x38, 0x68, 0x78, 0xB0
    uint32_t nacksReceived = 0;     // 0x20, 0x30, 0x48
    uint32_t bytesSent = 0;         // address and data bytes this TWI clocked out as master
    uint32_t busErrors = 0;
};

class TwiController : public I2cWire::Device {
public:
    TwiController(std::string name, TwiHost &host, I2cWire &wire);

    // ---- CPU side (the register accesses of the chip).
    uint8_t readTwcr() const;
    void writeTwcr(uint8_t value, SimTime cpuNow);
    uint8_t readTwsr() const { return static_cast<uint8_t>(status_ | prescalerBits_); }
    void writeTwsr(uint8_t value) { prescalerBits_ = value & 0x03; }
    uint8_t readTwdr() const { return twdr_; }
    void writeTwdr(uint8_t value);
    uint8_t twbr = 0;
    uint8_t twar = 0xFE;
    uint8_t twamr = 0;

    // ---- Observation.
    const std::string &name() const { return name_; }
    uint8_t status() const { return status_; }
    bool interruptFlag() const { return twint_; }
    const TwiCounters &counters() const { return counters_; }
    // Called with every status the TWI reports (TWINT set), for tests.
    std::function<void(uint8_t status, SimTime at)> onStatus;

    // The SCL half period in ns at the current TWBR and prescaler.
    SimTime halfPeriodNs() const;

    void linesChanged(SimTime now, bool sclBefore, bool sdaBefore) override;

private:
    enum class Role { Idle, Master, Slave, Ignoring };
    enum class Unit { Address, Data };
    enum class MasterStep { None, Start, Byte, RepeatedStart, Stop };
    // What the TWI waits for while TWINT is set, i.e. what clearing it resumes.
    enum class Pending { Nothing, MasterNext, SlaveNext, Decision };

    bool enabled() const;
    bool bit(int position) const { return (control_ >> position) & 1; }
    SimTime cycles(int64_t count) const;
    void schedule(SimTime at, std::function<void()> action);
    void setStatus(uint8_t status, SimTime now);
    void setInterrupt(bool on);
    void pullScl(bool low, SimTime now) { wire_.pullScl(handle_, low, now); }
    void pullSda(bool low, SimTime now) { wire_.pullSda(handle_, low, now); }
    void releaseAll(SimTime now);
    void disable(SimTime now);

    // CPU command, on the bus's clock.
    void resume(SimTime now, bool interruptCleared);
    void resumeMaster(SimTime now);
    void resumeSlave(SimTime now);

    // Master.
    void requestStart(SimTime now);
    void tryStart(SimTime now);
    void masterLowPhase(SimTime now);
    void masterLowElapsed(uint64_t generation, SimTime now);
    void masterReleaseWhenReady(SimTime now);
    void masterHighElapsed(uint64_t generation, SimTime now);
    void loseArbitration(SimTime now);
    void finishMasterByte(SimTime now);
    void masterStopDone(SimTime now);

    // Lines.
    void onStart(SimTime now);
    void onStop(SimTime now);
    void onSclRise(SimTime now);
    void onSclFall(SimTime now);
    void driveDataBit(SimTime now);
    void beginByte(Unit unit, bool transmitter, uint8_t value);
    // A START or STOP now would cut a bit: legal only while the first clock
    // of a byte is high (that is how both conditions look).
    bool midByte() const { return clocks_ > 1; }

    // Slave.
    void decideAck(SimTime now);
    bool addressMatches(uint8_t addressByte) const;
    void finishSlaveByte(SimTime now, bool acknowledged);

    std::string name_;
    TwiHost &host_;
    I2cWire &wire_;
    int handle_;

    // Registers.
    uint8_t control_ = 0; // TWCR without TWINT and TWWC
    bool twint_ = false;
    bool twwc_ = false;
    uint8_t twdr_ = 0xFF;
    uint8_t status_ = twi_status::kNoInfo;
    uint8_t reported_ = twi_status::kNoInfo; // the last status TWINT announced (TWSR reads 0xF8 after)
    uint8_t prescalerBits_ = 0;

    // Bus view.
    bool busBusy_ = false;
    SimTime busBusySince_ = 0;
    SimTime busFreeAt_ = 0;
    bool startRequested_ = false;
    uint64_t startGeneration_ = 0;

    // The current byte (9 clocks: 8 data bits and the acknowledge).
    Role role_ = Role::Idle;
    Unit unit_ = Unit::Address;
    bool transmitter_ = false; // this TWI drives the 8 data bits
    uint8_t shiftOut_ = 0;
    uint8_t shiftIn_ = 0;
    int clocks_ = 0;           // SCL rising edges seen in the current byte
    bool ackDriven_ = false;   // this TWI pulls SDA for the acknowledge
    bool ackSeen_ = false;     // the acknowledge bit read at the 9th clock
    bool readDirection_ = false;   // the address byte's R/W bit
    bool generalCall_ = false;
    bool lostInAddress_ = false;
    bool slaveLastByte_ = false;   // slave transmitter sent with TWEA = 0
    bool masterReceiverAck_ = false;
    Pending pending_ = Pending::Nothing;

    // Master clock.
    MasterStep step_ = MasterStep::None;
    uint64_t clockGeneration_ = 0;
    SimTime lowSince_ = 0;
    bool startConditionSent_ = false; // repeated START: SDA has fallen
    uint64_t dataGeneration_ = 0;      // SDA changes scheduled for the current byte

    TwiCounters counters_;
};

} // namespace ronny::emu

#endif
