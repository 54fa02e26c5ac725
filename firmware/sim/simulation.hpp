// The simulated robot: the three units' real firmware cores (the same C code
// as on the chips) running on a simulated I2C bus and UART in a simulated
// maze, advanced by one discrete clock.
//
//   SimulationOptions options;
//   options.seed = 7;
//   Simulation sim(maze, options);
//   sim.setMode(RobotMode::Autonomous);   // the switch on the robot
//   sim.pressStart();                      // the start button
//   sim.runUntil(sim.now() + 100 * kMillisecond);
//   std::vector<uint8_t> bytes = sim.pcRead(); // what the Bluetooth link delivered
//   sim.pcWrite(frame);                     // bytes from the PC (115200 baud)
//
// Time only moves in runUntil/step, as fast as the host can compute. For
// real time, call runUntil(wall-clock nanoseconds since the start) every few
// milliseconds and pass pcRead() on, as `ronny sim` (app/cli/cmd_sim.cpp)
// does; the bytes then arrive as a 115200-baud serial port delivers them. Everything is
// deterministic for a maze, seed and sequence of calls: the same inputs give
// byte-identical PC streams. Not thread safe: call from one thread.
#ifndef RONNY_SIM_SIMULATION_HPP
#define RONNY_SIM_SIMULATION_HPP

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "sim/maze.hpp"
#include "sim/mission_observer.hpp"
#include "sim/mission_report.hpp"
#include "sim/pc_stream_monitor.hpp"
#include "sim/robot_frame.hpp"
#include "sim/sim_time.hpp"
#include "sim/world.hpp"

namespace ronny::sim {

enum class RobotMode { Autonomous, Manual };

// Whose rule makes the distances of the sensor unit's 0x40: the project's
// sensor core, or the 2015 sensor unit's (sim/readings_2015.hpp), for
// running our control and communication units against an original
// sensor unit's readings.
enum class SensorReadingRule { Project, Original2015 };

struct SimulationOptions {
    uint64_t seed = 1;
    RobotMode mode = RobotMode::Autonomous; // switch position at power-on
    WorldOptions world;
    SensorReadingRule readings = SensorReadingRule::Project;
};

// How often the world's physics is stepped (encoder edges, collisions).
constexpr SimTime kPhysicsStep = 250 * kMicrosecond;

// Figures of the simulated hardware, for tests and diagnostics.
struct SimulationCounters {
    uint32_t busTransactions = 0;
    uint32_t busArbitrations = 0;
    uint32_t busNacks = 0;
    uint32_t busDropped = 0;     // frames given up after the retries, all units
    uint32_t busRejected = 0;    // frames refused by a full transmit queue
    double busLoad = 0.0;        // share of time the bus was busy
    uint32_t uartOverflows = 0;  // frames the comm unit's transmit ring refused
    uint64_t bytesToPc = 0;
};

// What the robot's units believe and do at one instant, for traces.
struct RobotSnapshot {
    SimTime at = 0;
    const char *state = "";            // control_mission_state_name
    MapCoordinate position;            // the control unit's idea of its square
    int heading = 0;                   // control_direction (0 north, clockwise)
    uint16_t distancesMm[5] = {};      // the sensor unit's last 0x40, in 0x40 order
    int leftPwm = 0, rightPwm = 0;     // signed motor outputs
};

class Simulation {
public:
    // The maze must pass checkMaze (std::invalid_argument otherwise).
    Simulation(const Maze &maze, const SimulationOptions &options = {});
    ~Simulation();
    Simulation(const Simulation &) = delete;
    Simulation &operator=(const Simulation &) = delete;

    // ---- Time.
    SimTime now() const;
    // Runs every event up to and including `until`; the clock then reads `until`.
    void runUntil(SimTime until);
    void step(SimTime duration) { runUntil(now() + duration); }

    // ---- The PC side of the Bluetooth serial link.
    void pcWrite(const uint8_t *bytes, size_t length);
    void pcWrite(const std::vector<uint8_t> &bytes) { pcWrite(bytes.data(), bytes.size()); }
    // Bytes that reached the PC since the last call, at 115200-baud timing.
    std::vector<uint8_t> pcRead();

    // ---- The robot's own controls.
    void setMode(RobotMode mode);
    void pressStart();
    // Back to power-on with the same maze and options.
    void reset();

    // ---- Observation.
    const World &world() const;
    RobotMode mode() const;
    // The tone the comm unit's buzzer sounds now (0: silent).
    uint16_t buzzerHz() const;
    // Firmware state names (control_mission_state_name), e.g. "search".
    const char *missionStateName() const;
    int missionState() const;     // control_mission_state
    bool missionStopped() const;  // the control unit finished (done, or ended without the goal) or gave up (aborted)
    const MissionObserver &mission() const;
    MissionReport missionReport() const;
    const PcStreamMonitor &pcStream() const; // everything delivered to the PC, decoded
    SimulationCounters counters() const;
    RobotSnapshot snapshot() const;

private:
    struct Machine;
    SimulationOptions options_;
    Maze maze_;
    std::unique_ptr<Machine> machine_;
};

} // namespace ronny::sim

#endif
