// The TWI model against the ATmega1284P datasheet: the status codes of the
// four modes in the order its flow charts give them, general call, NACK,
// repeated START, clock stretching and synchronisation, arbitration on the
// address and on data bytes (with the loser addressed by the winner), and
// the SCL clock the bit-rate register sets.
#include <gtest/gtest.h>

#include <algorithm>

#include "emu/atmega1284p.hpp"
#include "tests/firmware/emu/twi_test_bench.hpp"

namespace ronny::emu::test {
namespace {

using namespace twi_status;
using Statuses = std::vector<uint8_t>;

constexpr uint32_t k20MHz = 20000000;
constexpr uint32_t k18MHz = 18432000;
constexpr uint8_t kControl = 0x09, kSensor = 0x0A, kComm = 0x0B;

// Starts a frame of a unit of its own to `to` (a unit that is not one of
// the contenders), so that the frames sent in the next microseconds wait
// for its STOP and then all start at the same moment.
void occupyBus(TwiBench &bench, uint8_t to)
{
    bench.add("holder", k20MHz, 20, 0x23).send({to, {0x00}});
    bench.runFor(3 * kUs);
}

TEST(TwiBus, MasterTransmitterAndSlaveReceiverGiveTheDatasheetStatuses)
{
    TwiBench bench;
    BusUnit &master = bench.add("control", k20MHz, 20, kControl);
    BusUnit &slave = bench.add("comm", k18MHz, 18, kComm);
    master.send({kComm, {0x30, 0x11, 0x22}});
    bench.runUntilQuiet();

    EXPECT_EQ(master.statuses(), (Statuses{kStart, kMtSlaAck, kMtDataAck, kMtDataAck, kMtDataAck}));
    EXPECT_EQ(slave.statuses(), (Statuses{kSrSlaAck, kSrDataAck, kSrDataAck, kSrDataAck, kSrStop}));
    ASSERT_EQ(slave.received().size(), 1u);
    EXPECT_EQ(slave.received()[0].bytes, (std::vector<uint8_t>{0x30, 0x11, 0x22}));
    ASSERT_EQ(bench.monitor.transfers().size(), 1u);
    const I2cTransfer &wire = bench.monitor.transfers()[0];
    EXPECT_EQ(wire.addressByte, kComm << 1);
    EXPECT_TRUE(wire.complete());
    EXPECT_TRUE(wire.endedByStop);
    EXPECT_EQ(wire.clockRises, 4 * 9 + 1); // nine per byte, and the one the STOP rides on
}

TEST(TwiBus, NobodyAtTheAddressIsANack)
{
    TwiBench bench;
    BusUnit &master = bench.add("control", k20MHz, 20, kControl);
    bench.add("comm", k18MHz, 18, kComm);
    master.send({0x33, {0x01}});
    bench.runFor(40 * kUs);
    ASSERT_GE(master.statuses().size(), 2u);
    EXPECT_EQ(master.statuses()[0], kStart);
    EXPECT_EQ(master.statuses()[1], kMtSlaNack);
    EXPECT_FALSE(bench.monitor.transfers().front().complete());
}

TEST(TwiBus, GeneralCallReachesEveryUnitThatEnabledIt)
{
    TwiBench bench;
    BusUnit &sensor = bench.add("sensor", k20MHz, 20, kSensor);
    BusUnit &control = bench.add("control", k20MHz, 20, kControl);
    BusUnit &comm = bench.add("comm", k18MHz, 18, kComm);
    BusUnit &deaf = bench.add("deaf", k20MHz, 20, 0x20, false);
    sensor.send({0x00, {0x40, 1, 2, 3}});
    bench.runUntilQuiet();

    const Statuses gcall{kSrGcallAck, kSrGcallDataAck, kSrGcallDataAck, kSrGcallDataAck, kSrGcallDataAck, kSrStop};
    EXPECT_EQ(control.statuses(), gcall);
    EXPECT_EQ(comm.statuses(), gcall);
    EXPECT_TRUE(deaf.statuses().empty());
    for (BusUnit *unit : {&control, &comm}) {
        ASSERT_EQ(unit->received().size(), 1u);
        EXPECT_EQ(unit->received()[0], (Frame{0x00, {0x40, 1, 2, 3}}));
    }
}

TEST(TwiBus, SlaveThatStopsAcknowledgingEndsTheFrameWithDataNack)
{
    TwiBench bench;
    BusUnit &master = bench.add("control", k20MHz, 20, kControl);
    BusUnit &slave = bench.add("comm", k18MHz, 18, kComm);
    slave.acceptBytes = 1; // TWEA = 0 after the first byte: the second is not acknowledged
    master.send({kComm, {0xAA, 0xBB}});
    bench.runFor(150 * kUs);
    ASSERT_GE(master.statuses().size(), 4u);
    EXPECT_EQ((Statuses(master.statuses().begin(), master.statuses().begin() + 4)),
              (Statuses{kStart, kMtSlaAck, kMtDataAck, kMtDataNack}));
    ASSERT_GE(slave.statuses().size(), 3u);
    EXPECT_EQ((Statuses(slave.statuses().begin(), slave.statuses().begin() + 3)),
              (Statuses{kSrSlaAck, kSrDataAck, kSrDataNack}));
}

TEST(TwiBus, MasterReceiverReadsTheSlaveTransmitter)
{
    TwiBench bench;
    BusUnit &master = bench.add("control", k20MHz, 20, kControl);
    BusUnit &slave = bench.add("sensor", k20MHz, 20, kSensor);
    slave.slaveReply = {0x5A, 0xC3, 0x0F};
    master.send({kSensor, {0, 0, 0}, true});
    bench.runUntilQuiet();
    EXPECT_EQ(master.statuses(), (Statuses{kStart, kMrSlaAck, kMrDataAck, kMrDataAck, kMrDataNack}));
    EXPECT_EQ(slave.statuses(), (Statuses{kStSlaAck, kStDataAck, kStDataAck, kStDataNack}));
    ASSERT_EQ(master.sent().size(), 1u);
    EXPECT_EQ(master.sent()[0].bytes, (std::vector<uint8_t>{0x5A, 0xC3, 0x0F}));
}

TEST(TwiBus, RepeatedStartEndsTheFirstSlavesFrame)
{
    TwiBench bench;
    BusUnit &master = bench.add("control", k20MHz, 20, kControl);
    BusUnit &comm = bench.add("comm", k18MHz, 18, kComm);
    BusUnit &sensor = bench.add("sensor", k20MHz, 20, kSensor);
    // Two frames queued together: the routine sends the second with STOP
    // and START at once; a repeated START needs TWSTA without TWSTO.
    master.send({kComm, {0x01}});
    bench.runFor(10 * kUs); // START, SLA+W, first byte under way
    bench.runUntilQuiet();
    master.send({kSensor, {0x02}});
    bench.runUntilQuiet();
    EXPECT_EQ(comm.received().size(), 1u);
    EXPECT_EQ(sensor.received().size(), 1u);

    // Now by hand: SLA+W to comm, then TWSTA while still master.
    TwiController &twi = master.twi();
    master.latency = 1000 * kUs; // the routine stays out of the way
    twi.writeTwcr((1u << mega::kTwen) | (1u << mega::kTwea) | (1u << mega::kTwsta), bench.now);
    bench.runFor(20 * kUs);
    ASSERT_EQ(twi.status(), kStart);
    twi.writeTwdr(kComm << 1);
    twi.writeTwcr((1u << mega::kTwint) | (1u << mega::kTwen) | (1u << mega::kTwea), bench.now);
    bench.runFor(40 * kUs);
    ASSERT_EQ(twi.status(), kMtSlaAck);
    twi.writeTwcr((1u << mega::kTwint) | (1u << mega::kTwen) | (1u << mega::kTwea) | (1u << mega::kTwsta), bench.now);
    bench.runFor(40 * kUs);
    EXPECT_EQ(twi.status(), kRepeatedStart);
    EXPECT_EQ(comm.statuses().back(), kSrStop); // a repeated START ends the slave's frame too
    EXPECT_FALSE(bench.monitor.transfers().back().endedByStop);
}

TEST(TwiBus, SlowSlaveStretchesTheClockAndNothingIsLost)
{
    TwiBench bench;
    BusUnit &master = bench.add("control", k20MHz, 20, kControl);
    BusUnit &slave = bench.add("comm", k18MHz, 18, kComm);
    slave.latency = 300 * kUs; // a slave busy in another interrupt
    master.send({kComm, {1, 2, 3, 4}});
    bench.runUntilQuiet();
    ASSERT_EQ(slave.received().size(), 1u);
    EXPECT_EQ(slave.received()[0].bytes, (std::vector<uint8_t>{1, 2, 3, 4}));
    // Five bytes, each held 300 us after its acknowledge.
    const I2cTransfer &wire = bench.monitor.transfers().front();
    EXPECT_GT(wire.end - wire.start, 5 * 300 * kUs);
}

TEST(TwiBus, BitRateRegisterSetsTheClock)
{
    for (const auto &[hz, twbr] : {std::pair<uint32_t, uint8_t>{k20MHz, 20}, {k18MHz, 18}, {k20MHz, 72}}) {
        TwiBench bench;
        BusUnit &master = bench.add("master", hz, twbr, kControl);
        bench.add("slave", k20MHz, 20, kComm).latency = kUs / 2;
        master.latency = kUs / 2;
        bench.monitor.recordClock(true);
        master.send({kComm, {0x55}});
        bench.runUntilQuiet();
        const auto &rises = bench.monitor.clockRises();
        ASSERT_GE(rises.size(), 9u);
        // Within the address byte no one stretches: eight periods of the datasheet's
        // f_SCL = f_CPU / (16 + 2 * TWBR).
        const double periodNs = static_cast<double>(rises[8] - rises[0]) / 8.0;
        const double expected = 1e9 * (16.0 + 2.0 * twbr) / hz;
        EXPECT_NEAR(periodNs, expected, 1.0) << "TWBR " << int(twbr) << " at " << hz << " Hz";
    }
}

TEST(TwiBus, TwoMastersAtOnceArbitrateOnTheAddressAndTheLoserRetries)
{
    TwiBench bench;
    BusUnit &sensor = bench.add("sensor", k20MHz, 20, kSensor);
    BusUnit &comm = bench.add("comm", k18MHz, 18, kComm);
    BusUnit &control = bench.add("control", k20MHz, 20, kControl);
    BusUnit &sink = bench.add("sink", k20MHz, 20, 0x30, false);
    // The frame that holds the bus addresses neither contender (an addressed
    // unit would first answer its STOP status, 0xA0).
    occupyBus(bench, 0x30);
    sensor.send({0x00, {0x40, 0x01}}); // general call: address 0 wins every bit
    comm.send({kControl, {0x31}});
    bench.runUntilQuiet();

    EXPECT_EQ(comm.twi().counters().arbitrationLost, 1u);
    EXPECT_EQ(sensor.twi().counters().arbitrationLost, 0u);
    EXPECT_EQ(comm.retries(), 1);
    // The loser was called by the winner (general call) while losing: 0x78.
    EXPECT_NE(std::find(comm.statuses().begin(), comm.statuses().end(), kSrArbLostGcallAck), comm.statuses().end());
    // Nothing lost: every frame reached its receivers.
    ASSERT_EQ(sink.received().size(), 1u);
    ASSERT_EQ(comm.received().size(), 1u); // the general call, received while losing
    EXPECT_EQ(comm.received()[0], (Frame{0x00, {0x40, 0x01}}));
    ASSERT_EQ(control.received().size(), 2u);
    EXPECT_EQ(control.received()[0], (Frame{0x00, {0x40, 0x01}}));
    EXPECT_EQ(control.received()[1], (Frame{kControl, {0x31}}));
    // Both STARTs were on the wire at once: one transfer, not two, began then.
    const auto &transfers = bench.monitor.transfers();
    ASSERT_EQ(transfers.size(), 3u);
    EXPECT_TRUE(std::all_of(transfers.begin(), transfers.end(), [](const I2cTransfer &t) { return t.complete(); }));
}

TEST(TwiBus, ArbitrationOnADataByte)
{
    TwiBench bench;
    BusUnit &a = bench.add("a", k20MHz, 20, 0x21);
    BusUnit &b = bench.add("b", k20MHz, 20, 0x22);
    BusUnit &target = bench.add("target", k18MHz, 18, kComm);
    occupyBus(bench, kComm);
    a.send({kComm, {0x41, 0x10}}); // same address, first data byte differs in bit 1
    b.send({kComm, {0x43, 0x20}});
    bench.runUntilQuiet();
    EXPECT_EQ(a.twi().counters().arbitrationLost + b.twi().counters().arbitrationLost, 1u);
    EXPECT_EQ(b.twi().counters().arbitrationLost, 1u); // it sent the 1
    EXPECT_NE(std::find(b.statuses().begin(), b.statuses().end(), kArbitrationLost), b.statuses().end());
    ASSERT_EQ(target.received().size(), 3u);
    EXPECT_EQ(target.received()[1], (Frame{kComm, {0x41, 0x10}}));
    EXPECT_EQ(target.received()[2], (Frame{kComm, {0x43, 0x20}}));
}

TEST(TwiBus, LoserAddressedByTheWinnerReceivesItsFrame)
{
    TwiBench bench;
    BusUnit &control = bench.add("control", k20MHz, 20, kControl);
    BusUnit &comm = bench.add("comm", k18MHz, 18, kComm);
    bench.add("sink", k20MHz, 20, 0x30);
    occupyBus(bench, 0x30);
    // SLA+W 0x12 (to control) beats 0x16 (to comm): comm wins, and control,
    // losing, hears its own address: 0x68.
    control.send({kComm, {0x30, 0x05}});
    comm.send({kControl, {0x31}});
    bench.runUntilQuiet();
    EXPECT_NE(std::find(control.statuses().begin(), control.statuses().end(), kSrArbLostSlaAck),
              control.statuses().end());
    EXPECT_EQ(control.twi().counters().arbitrationLost, 1u);
    EXPECT_EQ(comm.twi().counters().arbitrationLost, 0u);
    ASSERT_EQ(comm.received().size(), 1u);
    EXPECT_EQ(comm.received()[0], (Frame{kComm, {0x30, 0x05}}));
    ASSERT_EQ(control.received().size(), 1u);
    EXPECT_EQ(control.received()[0], (Frame{kControl, {0x31}}));
}

TEST(TwiBus, ClockSynchronisationTakesTheLongestLowAndTheShortestHigh)
{
    TwiBench bench;
    BusUnit &fast = bench.add("fast", k20MHz, 20, 0x21);
    BusUnit &slow = bench.add("slow", k20MHz, 20, 0x22);
    BusUnit &target = bench.add("target", k20MHz, 20, kComm);
    occupyBus(bench, kComm);
    fast.send({kComm, {0x7F}});
    slow.send({kComm, {0x7F}}); // identical frames: neither loses, they clock together
    while (fast.statuses().empty() || slow.statuses().empty())
        bench.runFor(kUs / 10);
    ASSERT_EQ(fast.statuses()[0], kStart);
    ASSERT_EQ(slow.statuses()[0], kStart);
    // From the address byte on, each clocks at its own rate.
    fast.twi().twbr = 12;
    slow.twi().twbr = 40;
    bench.monitor.recordClock(true);
    bench.runUntilQuiet();
    const auto &rises = bench.monitor.clockRises();
    ASSERT_GE(rises.size(), 9u);
    // Low: the slow master's 8 + 40 cycles; high: the fast master's 8 + 12.
    const double periodNs = static_cast<double>(rises[8] - rises[1]) / 7.0;
    EXPECT_NEAR(periodNs, 50.0 * ((8 + 40) + (8 + 12)), 20.0);
    EXPECT_EQ(target.received().size(), 2u); // the holder's frame and one copy of the 0x7F frame
    EXPECT_EQ(fast.sent().size(), 1u);
    EXPECT_EQ(slow.sent().size(), 1u);
}

TEST(TwiBus, AddressMaskWidensTheSlaveAddress)
{
    TwiBench bench;
    BusUnit &master = bench.add("master", k20MHz, 20, kControl);
    BusUnit &slave = bench.add("slave", k20MHz, 20, 0x10);
    slave.twi().twamr = 0x03 << 1; // ignore the two low address bits
    master.send({0x13, {0x01}});
    bench.runUntilQuiet();
    ASSERT_EQ(slave.received().size(), 1u);
    master.send({0x14, {0x02}});
    bench.runFor(60 * kUs);
    EXPECT_EQ(slave.received().size(), 1u);
}

TEST(TwiBus, WritingTheDataRegisterWhileBusySetsTheCollisionFlag)
{
    TwiBench bench;
    BusUnit &unit = bench.add("unit", k20MHz, 20, kControl);
    unit.twi().writeTwdr(0x12); // TWINT is clear
    EXPECT_TRUE(unit.twi().readTwcr() & (1u << mega::kTwwc));
    EXPECT_EQ(unit.twi().readTwdr(), 0xFF);
}

// A device of the test's own that breaks the rules: a START in the middle
// of a byte.
class Rogue : public I2cWire::Device {
public:
    explicit Rogue(I2cWire &wire) : wire_(wire), handle_(wire.attach(this)) {}
    void linesChanged(SimTime, bool, bool) override {}
    void pullSda(bool low, SimTime now) { wire_.pullSda(handle_, low, now); }

private:
    I2cWire &wire_;
    int handle_;
};

TEST(TwiBus, StartInTheMiddleOfAByteIsABusError)
{
    TwiBench bench;
    BusUnit &master = bench.add("master", k20MHz, 20, kControl);
    BusUnit &slave = bench.add("slave", k18MHz, 18, kComm);
    Rogue rogue(bench.wire);
    master.send({kComm, {0xFF, 0xFF}});
    while (master.statuses().size() < 2)
        bench.runFor(kUs / 10);
    ASSERT_EQ(master.statuses()[1], kMtSlaAck);
    // Three clocks into the first data byte (all ones: SDA high), while SCL is high.
    bench.monitor.recordClock(true);
    while (bench.monitor.clockRises().size() < 3 || !bench.wire.scl())
        bench.runFor(kUs / 20);
    rogue.pullSda(true, bench.now);
    bench.runFor(kUs / 5);
    rogue.pullSda(false, bench.now);
    bench.runFor(50 * kUs);
    EXPECT_NE(std::find(master.statuses().begin(), master.statuses().end(), kBusError), master.statuses().end());
    EXPECT_NE(std::find(slave.statuses().begin(), slave.statuses().end(), kBusError), slave.statuses().end());
}

} // namespace
} // namespace ronny::emu::test
