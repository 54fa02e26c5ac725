// libFuzzer target for the emulator's USART fed from the PC's side, as
// `ronny-emu serve` feeds it from the pseudo-terminal: the input is what a
// PC writes, handed to the serial line (firmware/emu/pc_serial_line.cpp)
// as fast as it takes it, into the communication unit's real image on an
// emulated chip with all its peripherals (alone on its bus). The line never
// holds more than PcSerialLine::kMaxBacklog bytes; every byte it took
// reaches the unit's USART as one frame without a framing or overrun error;
// the chip never crashes. The size limit is past the backlog.
//
// The image: $RONNY_FUZZ_COMM_IMAGE (the ctest test gives the build's
// ronny_comm.elf).
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "emu/atmega1284p.hpp"
#include "emu/board_2015.hpp"
#include "emu/chip.hpp"
#include "emu/chip_peripherals.hpp"
#include "emu/elf_image.hpp"
#include "emu/event_queue.hpp"
#include "emu/i2c_wire.hpp"
#include "emu/pc_serial_line.hpp"

using namespace ronny::emu;
using ronny::sim::kMicrosecond;
using ronny::sim::kMillisecond;

namespace {

// The bus's clock for a chip alone on it.
class LoneBusClock : public BusClock {
public:
    SimTime busNow() const override { return now; }
    void atBusTime(SimTime at, std::function<void()> action) override { events.schedule(at, std::move(action)); }
    SimTime now = 0;
    EventQueue<SimTime> events;
};

struct CommUnit {
    explicit CommUnit(const ElfImage &image)
        : chip("comm", image, board::kCommHz), peripherals(chip, wire, clock, AnalogBoard{[](int) { return 0.0; }}),
          line(chip, peripherals.gpio, kRxd0, kTxd0, board::kPcBaud)
    {
    }
    // As the robot runs its chips: slices of 1 us, the bus's events between.
    void runUntil(SimTime until)
    {
        while (clock.now < until && !chip.crashed()) {
            const SimTime next = std::min({until, clock.events.next(), clock.now + kMicrosecond});
            chip.runUntil(next);
            clock.now = next;
            clock.events.runDue(next);
        }
    }

    I2cWire wire;
    LoneBusClock clock;
    Chip chip;
    ChipPeripherals peripherals;
    PcSerialLine line;
};

const ElfImage &commImage()
{
    static const ElfImage image = [] {
        const char *path = std::getenv("RONNY_FUZZ_COMM_IMAGE");
        if (path == nullptr) {
            std::fprintf(stderr, "emu_usart_fuzz: set RONNY_FUZZ_COMM_IMAGE to the communication unit's image\n");
            std::exit(2);
        }
        return loadElfImage(path, mega::kDeviceName);
    }();
    return image;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, std::size_t size)
{
    CommUnit unit(commImage());
    // Until the firmware has switched its receiver on (well under 100 ms).
    while (!(unit.chip.reg(mega::kUcsr0b) & (1u << mega::kRxen)) && unit.clock.now < 100 * kMillisecond)
        unit.runUntil(unit.clock.now + 100 * kMicrosecond);
    if (!(unit.chip.reg(mega::kUcsr0b) & (1u << mega::kRxen)))
        std::abort();
    std::size_t taken = 0;
    while (taken < size) {
        const std::size_t before = unit.line.backlog(unit.clock.now);
        const std::size_t took = unit.line.write(data + taken, size - taken, unit.clock.now);
        if (before + took > PcSerialLine::kMaxBacklog)
            std::abort();
        taken += took;
        unit.runUntil(unit.clock.now + kMillisecond);
        if (unit.chip.crashed())
            std::abort();
    }
    // Every byte on the wire, then one byte time for the last frame's stop bit.
    while (unit.line.backlog(unit.clock.now) > 0 && !unit.chip.crashed())
        unit.runUntil(unit.clock.now + kMillisecond);
    unit.runUntil(unit.clock.now + unit.line.bitTime(10));
    const Usart &usart = unit.peripherals.usart;
    if (unit.chip.crashed() || unit.line.bytesSent() != size || usart.framesReceived() != size ||
        usart.receiveErrors() != 0)
        std::abort();
    return 0;
}
