// The whole robot on emulated chips: the three firmware images, each on
// its own emulated ATmega1284P at its clock, their TWIs on one I2C bus, the
// communication unit's UART to the PC, and the simulator's world (maze,
// body, motors, sensors; firmware/sim's World, the same one `ronny sim`
// steps) wired to the pins as board_2015.hpp says.
//
//   EmulatedRobot robot(maze, images, options);
//   robot.pressStart();
//   robot.runUntil(robot.now() + 100 * sim::kMillisecond);
//   std::vector<uint8_t> toPc = robot.pcRead();
//
// Time: one shared clock in nanoseconds. The chips run in turn in slices
// of `quantum` (1 us), each up to the same moment; the bus, the world and
// the serial line act between the slices, so a chip sees another's doing
// at most one slice late (the TWIs stretch the clock meanwhile, as real
// ones do). A chip whose CPU goes round an idle loop (idle_loop.hpp) is not
// run until an event or another chip reaches it, and every chip is settled
// at the end of runUntil. While every chip sleeps or idles and the bus is
// idle, the slices in which nothing can happen are skipped at once, up to
// the one in which the first chip's next event comes due. The world is stepped every 250 us with
// the motor duty of the step before, and the encoder edges of each step are
// put on the pins at the moments they happen.
#ifndef RONNY_EMU_EMULATED_ROBOT_HPP
#define RONNY_EMU_EMULATED_ROBOT_HPP

#include <array>
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "emu/board_2015.hpp"
#include "emu/chip.hpp"
#include "emu/chip_peripherals.hpp"
#include "emu/event_queue.hpp"
#include "emu/i2c_monitor.hpp"
#include "emu/i2c_wire.hpp"
#include "emu/pc_serial_line.hpp"
#include "emu/pin_signals.hpp"
#include "sim/maze.hpp"
#include "sim/mission_observer.hpp"
#include "sim/mission_report.hpp"
#include "sim/pc_stream_monitor.hpp"
#include "sim/world.hpp"

namespace ronny::emu {

struct EmulatorImages {
    std::string control, sensor, comm; // .elf paths
    const std::string &of(Unit unit) const;
};

enum class SwitchPosition { Autonomous, Manual };

struct EmulatorOptions {
    uint64_t seed = 1;
    SwitchPosition mode = SwitchPosition::Autonomous; // the switch at power-on
    sim::WorldOptions world;
    // The chips' slices: short while the bus is busy, longer while it is idle.
    SimTime quantum = 1 * sim::kMicrosecond;
    SimTime idleQuantum = 4 * sim::kMicrosecond;
    bool timeEachUnit = false; // wall time per chip, for the bench
    bool countInstructions = false; // Chip::countInstructions (slower)
    // Skip the slices in which every chip sleeps (off: run them one by one,
    // for the tests that compare the two).
    bool skipSleep = true;
    // Do not run a CPU going round an idle loop until something reaches it
    // (Chip::skipIdleLoops; off: every instruction runs, for the tests and
    // the bench that compare the two).
    bool skipIdleLoops = true;
    // Each chip's EEPROM in a file of this folder (<unit>.eeprom, 4 KiB;
    // eeprom.hpp): blank when missing, written back after every byte. Empty:
    // blank EEPROMs in memory only.
    std::string eepromDir;
};

constexpr SimTime kPhysicsStep = 250 * sim::kMicrosecond;

class EmulatedRobot : public BusClock {
public:
    // Throws ImageError for a missing or wrong image, std::invalid_argument
    // for a maze the world cannot hold, std::runtime_error for an EEPROM
    // file that is not one (eeprom.hpp).
    EmulatedRobot(const sim::Maze &maze, const EmulatorImages &images, const EmulatorOptions &options = {});
    ~EmulatedRobot() override;
    EmulatedRobot(const EmulatedRobot &) = delete;
    EmulatedRobot &operator=(const EmulatedRobot &) = delete;

    // ---- Time. Stops early when a chip crashes.
    SimTime now() const { return now_; }
    void runUntil(SimTime until);

    // ---- The PC's side of the serial link. pcWrite takes what the PC's UART
    // can hold (PcSerialLine::kMaxBacklog bytes not yet on the wire) and
    // returns how many bytes it took; the caller keeps the rest.
    size_t pcWrite(const uint8_t *bytes, size_t length);
    size_t pcWrite(const std::vector<uint8_t> &bytes) { return pcWrite(bytes.data(), bytes.size()); }
    std::vector<uint8_t> pcRead();
    std::vector<SerialByte> pcReadTimed();

    // ---- The robot's own controls.
    void setMode(SwitchPosition mode);
    // Presses the start button and lets it go `holdFor` later.
    void pressStart(SimTime holdFor = board::kButtonPress);

    // ---- Observation.
    const sim::World &world() const { return *world_; }
    const sim::MissionObserver &mission() const { return *observer_; }
    sim::MissionReport missionReport() const;
    const sim::PcStreamMonitor &pcStream() const { return stream_; }
    Chip &chip(Unit unit) { return *chips_[index(unit)]; }
    const Chip &chip(Unit unit) const { return *chips_[index(unit)]; }
    ChipPeripherals &peripherals(Unit unit) { return *peripherals_[index(unit)]; }
    I2cMonitor &busMonitor() { return monitor_; }
    // The bus wires, for a test's own devices on the bus.
    I2cWire &wire() { return wire_; }
    const PcSerialLine &serialLine() const { return *serial_; }
    // The first crash of any chip.
    std::optional<Crash> crash() const;
    // Wall time each chip used (when options.timeEachUnit), seconds.
    double wallSeconds(Unit unit) const;
    // Wall time spent emulating (inside runUntil), seconds: a run paced to
    // the wall clock spends the rest waiting, so this is less than the time
    // it lasted.
    double wallSecondsTotal() const { return wallTotal_; }
    // The CPU time of this thread inside runUntil, seconds: on a shared
    // machine the wall time also counts the other processes' turns.
    double cpuSecondsTotal() const { return cpuTotal_; }
    // How many times the chips were run up to a moment (slices, less those
    // skipped while all slept).
    uint64_t steps() const { return steps_; }
    SwitchPosition mode() const { return mode_; }

    // BusClock.
    SimTime busNow() const override { return now_; }
    void atBusTime(SimTime at, std::function<void()> action) override;
    // Any action on the robot's clock (tests, the bench).
    void at(SimTime time, std::function<void()> action) { atBusTime(time, std::move(action)); }

private:
    static size_t index(Unit unit) { return static_cast<size_t>(unit); }
    void connectWorld();
    void connectEncoders();
    bool startButtonLevel(bool pressed) const;
    void physicsStep();
    double analogInput(Unit unit, int channel);
    void runChips(SimTime until);
    SimTime endOfSleep(SimTime sliceEnd, SimTime slice) const;

    EmulatorOptions options_;
    std::unique_ptr<sim::World> world_;
    std::unique_ptr<sim::MissionObserver> observer_;
    sim::PcStreamMonitor stream_;
    I2cWire wire_;
    I2cMonitor monitor_;
    std::array<std::unique_ptr<Chip>, kUnitCount> chips_;
    std::array<std::unique_ptr<ChipPeripherals>, kUnitCount> peripherals_;
    EventQueue<SimTime> events_;
    SimTime now_ = 0;
    bool crashed_ = false;
    SwitchPosition mode_;

    // The world's side of the pins.
    std::unique_ptr<DutyMeter> leftMotor_, rightMotor_, reference_;
    std::unique_ptr<PulseMeter> claw_;
    // Each wheel's encoder, on the connector the profile's harness plugs it
    // into (crossed, the 2015 harness: the left wheel's on INT1/PB1).
    std::array<std::unique_ptr<EncoderSignals>, 2> wheelEncoder_; // left, right
    std::unique_ptr<PcSerialLine> serial_;
    std::array<uint16_t, 5> irAdc_{};
    bool irFresh_ = false;
    uint16_t reflectanceAdc_ = 0;
    bool reflectanceFresh_ = false;
    std::vector<sim::EncoderEdge> edges_;

    std::array<double, kUnitCount> wall_{};
    double wallTotal_ = 0.0;
    double cpuTotal_ = 0.0;
    uint64_t steps_ = 0;
};

} // namespace ronny::emu

#endif
