#include "sim/simulation.hpp"

#include <algorithm>
#include <stdexcept>

#include "sim/i2c_bus.hpp"
#include "sim/maze_check.hpp"
#include "sim/readings_2015.hpp"
#include "sim/uart_link.hpp"

extern "C" {
#include "core/calibration/calibration_memory.h"
#include "core/comm/comm_unit.h"
#include "core/control/control_unit.h"
#include "core/sensor/adc_rounds.h"
#include "core/sensor/sensor_calibration.h"
#include "core/sensor/sensor_unit.h"
}

namespace ronny::sim {

namespace {

constexpr SimTime kControlTickPeriod = 2 * kMillisecond; // 500 Hz
// The sensor and comm units' main loops poll at least this often.
constexpr SimTime kMainLoopPeriod = 1 * kMillisecond;

control_mode firmwareMode(RobotMode mode)
{
    return mode == RobotMode::Manual ? CONTROL_MODE_MANUAL : CONTROL_MODE_AUTONOMOUS;
}

} // namespace

// Everything that exists from power-on to reset. Heap-allocated once so the
// context pointers the cores keep stay valid.
struct Simulation::Machine {
    // What a core's bus_send needs to find its own transmit queue.
    struct BusPort {
        Machine *machine;
        Unit unit;
    };

    Machine(const Maze &maze, const SimulationOptions &options);
    void runUntil(SimTime until);

    void physicsStep();
    void controlTick();
    void mainLoopPass();
    void busEvent();
    void uartEvent();
    void deliver(Unit unit, const bus_frame &frame);

    static Machine &of(void *context) { return *static_cast<BusPort *>(context)->machine; }
    static int busSend(void *context, uint8_t address, const uint8_t *frame, uint8_t length);
    static void setMotors(void *context, uint8_t leftPwm, uint8_t leftDirection, uint8_t rightPwm,
                          uint8_t rightDirection);
    static void setClaw(void *context, uint16_t pulseUs);
    static void setLeds(void *context, uint8_t leds);
    static void setReferencePwm(void *context, uint8_t duty);
    static int uartWrite(void *context, const uint8_t *bytes, uint8_t length);
    static void setTone(void *context, uint16_t hz);
    static void readLinkCounters(void *context, comm_link_counters *counters);
    static void startAdcRound(void *context);
    static int takeAdcRound(void *context, sensor_samples *samples);

    World world;
    I2cBus bus;
    UartLink uart;
    PcStreamMonitor stream;
    MissionObserver observer;
    BusPort ports[kUnitCount];
    // Each unit's EEPROM, holding the defaults: the simulated robot comes
    // calibrated, its world being the nominal robot the defaults describe.
    calibration_memory controlEeprom{};
    calibration_memory sensorEeprom{};
    control_unit control{};
    sensor_unit sensor{};
    adc_rounds sensorRounds{};
    // The sensor unit's ADC: a round converts at its start and is complete
    // by the next main-loop pass (about 0.6 ms on the chip).
    sensor_samples adcRound{};
    bool adcRoundReady = false;
    // With SensorReadingRule::Original2015: the 2015 rule's distances of
    // the round taken last, which replace the sensor core's in its 0x40.
    bool readings2015 = false;
    Readings2015 rule2015;
    Readings2015::Distances distances2015{};
    comm_unit comm{};
    RobotMode mode;
    SimTime now = 0;
    SimTime nextPhysics = kPhysicsStep;
    SimTime nextControl = kControlTickPeriod;
    SimTime nextMainLoop = kMainLoopPeriod;
    bool comparatorLevel = false;
    uint8_t leds = 0;
    uint16_t buzzerHz = 0;
    std::vector<EncoderEdge> edges;
    std::vector<uint8_t> fromPc;
    std::vector<uint8_t> toPc;
};

Simulation::Machine::Machine(const Maze &maze, const SimulationOptions &options)
    : world(maze, options.seed, options.world), observer(maze),
      readings2015(options.readings == SensorReadingRule::Original2015), mode(options.mode)
{
    for (Unit unit : kAllUnits)
        ports[static_cast<int>(unit)] = {this, unit};

    control_io io{};
    io.bus_send = &Machine::busSend;
    io.set_motors = &Machine::setMotors;
    io.set_claw = &Machine::setClaw;
    io.set_leds = &Machine::setLeds;
    control_init(&control, &io, &ports[static_cast<int>(Unit::Control)]);
    calibration_memory_erase(&controlEeprom);
    calibration_memory_store_defaults(&controlEeprom, &control_calibration_layout);
    const calibration_eeprom controlPort = calibration_memory_port(&controlEeprom);
    control_attach_eeprom(&control, &controlPort);
    control_mode_switch(&control, firmwareMode(mode), 0);

    sensor_unit_outputs sensorOut{};
    sensorOut.context = &ports[static_cast<int>(Unit::Sensor)];
    sensorOut.bus_send = &Machine::busSend;
    sensorOut.set_reference_pwm = &Machine::setReferencePwm;
    sensor_unit_init(&sensor, &sensorOut, 0);
    calibration_memory_erase(&sensorEeprom);
    calibration_memory_store_defaults(&sensorEeprom, &sensor_calibration_layout);
    const calibration_eeprom sensorPort = calibration_memory_port(&sensorEeprom);
    sensor_unit_attach_eeprom(&sensor, &sensorPort);
    const adc_round_port adc{this, &Machine::startAdcRound, &Machine::takeAdcRound};
    adc_rounds_init(&sensorRounds, &adc);
    comparatorLevel = world.comparatorAboveReference();
    sensor_unit_comparator(&sensor, comparatorLevel ? 1 : 0, 0);

    comm_unit_outputs commOut{};
    commOut.context = &ports[static_cast<int>(Unit::Comm)];
    commOut.bus_send = &Machine::busSend;
    commOut.uart_write = &Machine::uartWrite;
    commOut.set_tone = &Machine::setTone;
    commOut.read_link_counters = &Machine::readLinkCounters;
    comm_unit_init(&comm, &commOut, 0);
    edges.reserve(8);
}

// ---- Outputs of the cores.

int Simulation::Machine::busSend(void *context, uint8_t address, const uint8_t *frame, uint8_t length)
{
    auto *port = static_cast<BusPort *>(context);
    Machine &m = *port->machine;
    uint8_t original[RONNY_LEN_SENSOR_READINGS];
    if (m.readings2015 && port->unit == Unit::Sensor && length == RONNY_LEN_SENSOR_READINGS &&
        frame[0] == RONNY_HDR_SENSOR_READINGS) {
        ronny_pack_sensor_readings(original, sizeof original, m.distances2015.data());
        frame = original;
    }
    return bus_transmit_enqueue(&m.bus.transmitter(port->unit), address, frame, length);
}

void Simulation::Machine::setMotors(void *context, uint8_t leftPwm, uint8_t leftDirection,
                                    uint8_t rightPwm, uint8_t rightDirection)
{
    World &world = of(context).world;
    world.setMotorPwm(Wheel::Left, leftDirection == CONTROL_MOTOR_BACKWARD ? -leftPwm : leftPwm);
    world.setMotorPwm(Wheel::Right, rightDirection == CONTROL_MOTOR_BACKWARD ? -rightPwm : rightPwm);
}

void Simulation::Machine::setTone(void *context, uint16_t hz) { of(context).buzzerHz = hz; }

void Simulation::Machine::readLinkCounters(void *context, comm_link_counters *counters)
{
    Machine &m = of(context);
    const bus_transmit &tx = m.bus.transmitter(Unit::Comm);
    counters->arbitration_lost = tx.counters.arbitration_lost;
    counters->retries = tx.counters.retries;
    counters->frames_lost = tx.counters.dropped + bus_transmit_rejected(&tx) +
                            bus_queue_rejected(&m.bus.receiver(Unit::Comm));
    counters->uart_bytes_lost = 0; // the simulated PC's bytes always arrive
}

void Simulation::Machine::startAdcRound(void *context)
{
    Machine &m = *static_cast<Machine *>(context);
    // The sensor unit's hardware layer hands the core the channels in the
    // nominal harness's order (IR sensor n on ADC n-1): a robot wired
    // otherwise (the profile) gives the core the swapped readings.
    const auto ir = m.world.irAdcChannels();
    std::copy(ir.begin(), ir.end(), m.adcRound.ir_adc);
    m.adcRound.reflectance_adc = m.world.reflectanceAdc();
    m.adcRoundReady = false; // complete at the next pass
}

int Simulation::Machine::takeAdcRound(void *context, sensor_samples *samples)
{
    Machine &m = *static_cast<Machine *>(context);
    if (!m.adcRoundReady)
        return 0;
    *samples = m.adcRound;
    m.adcRoundReady = false;
    if (m.readings2015)
        m.distances2015 = m.rule2015.add(samples->ir_adc);
    return 1;
}

void Simulation::Machine::setClaw(void *context, uint16_t pulseUs)
{
    // No pulse: the servo is not driven and stays where it is.
    if (pulseUs == 0)
        return;
    // The servo goes to whichever named position the pulse is nearer.
    const unsigned middle = (CONTROL_CLAW_OPEN_PULSE_US + CONTROL_CLAW_CLOSED_PULSE_US) / 2;
    const bool openIsWider = CONTROL_CLAW_OPEN_PULSE_US > CONTROL_CLAW_CLOSED_PULSE_US;
    of(context).world.setClawOpen(openIsWider ? pulseUs > middle : pulseUs < middle);
}

void Simulation::Machine::setLeds(void *context, uint8_t leds) { of(context).leds = leds; }

void Simulation::Machine::setReferencePwm(void *context, uint8_t duty) { of(context).world.setReferenceDuty(duty); }

int Simulation::Machine::uartWrite(void *context, const uint8_t *bytes, uint8_t length)
{
    return of(context).uart.robotWrite(bytes, length) ? 1 : 0;
}

// ---- The clock.

void Simulation::Machine::runUntil(SimTime until)
{
    while (true) {
        const SimTime busNext = bus.nextEvent(now);
        const SimTime uartNext = uart.nextEvent(now);
        const SimTime next = std::min({nextPhysics, nextControl, nextMainLoop, busNext, uartNext});
        if (next > until)
            break;
        now = next;
        // Fixed order within one instant keeps runs reproducible. The bus
        // and the UART are asked again only after something that may have
        // given them work (nothing else changes them).
        bool gaveWork = false;
        if (now == nextPhysics) {
            physicsStep();
            nextPhysics += kPhysicsStep;
            gaveWork = true;
        }
        if (now == nextControl) {
            controlTick();
            nextControl += kControlTickPeriod;
            gaveWork = true;
        }
        if (now == nextMainLoop) {
            mainLoopPass();
            nextMainLoop += kMainLoopPeriod;
            gaveWork = true;
        }
        if ((gaveWork ? bus.nextEvent(now) : busNext) <= now) {
            busEvent();
            gaveWork = true;
        }
        if ((gaveWork ? uart.nextEvent(now) : uartNext) <= now)
            uartEvent();
    }
    now = std::max(now, until);
}

void Simulation::Machine::physicsStep()
{
    edges.clear();
    world.step(seconds(kPhysicsStep), edges);
    const uint32_t ms = firmwareMs(now);
    for (const EncoderEdge &edge : edges)
        sensor_unit_encoder_edge(&sensor, edge.connector, edge.channelA ? 1 : 0, edge.channelB ? 1 : 0, ms);
    const bool level = world.comparatorAboveReference();
    if (level != comparatorLevel) {
        comparatorLevel = level;
        sensor_unit_comparator(&sensor, level ? 1 : 0, ms);
    }
    observer.update(now, world);
}

void Simulation::Machine::controlTick() { control_tick(&control, firmwareMs(now)); }

void Simulation::Machine::mainLoopPass()
{
    const uint32_t ms = firmwareMs(now);
    adcRoundReady = sensorRounds.in_flight != 0; // the round started last pass is done
    adc_rounds_pass(&sensorRounds, &sensor, ms);
    comm_unit_tick(&comm, ms);
    // The note clock ticks at about 1 kHz, like the main loop here.
    comm_unit_note_ticks(&comm, 1);
}

void Simulation::Machine::busEvent()
{
    if (!bus.advance(now))
        return;
    // Each unit's main loop takes what arrived (at once: the host is fast).
    for (Unit unit : kAllUnits) {
        bus_frame frame;
        while (bus_queue_pop(&bus.receiver(unit), &frame))
            deliver(unit, frame);
    }
}

void Simulation::Machine::deliver(Unit unit, const bus_frame &frame)
{
    const uint32_t ms = firmwareMs(now);
    switch (unit) {
    case Unit::Control: control_bus_frame(&control, frame.data, frame.length, ms); break;
    case Unit::Sensor: sensor_unit_bus_frame(&sensor, frame.data, frame.length, ms); break;
    case Unit::Comm: comm_unit_bus_frame(&comm, frame.data, frame.length, ms); break;
    }
}

void Simulation::Machine::uartEvent()
{
    fromPc.clear();
    uart.advance(now, fromPc);
    for (uint8_t byte : fromPc)
        comm_unit_uart_byte(&comm, byte, firmwareMs(now));
    std::vector<uint8_t> arrived = uart.pcRead();
    if (!arrived.empty()) {
        stream.feed(arrived.data(), arrived.size(), now);
        toPc.insert(toPc.end(), arrived.begin(), arrived.end());
    }
}

// ---- Simulation.

namespace {
const Maze &checked(const Maze &maze)
{
    const auto problems = checkMaze(maze);
    if (!problems.empty())
        throw std::invalid_argument("invalid maze: " + describe(problems.front(), "maze"));
    return maze;
}
} // namespace

Simulation::Simulation(const Maze &maze, const SimulationOptions &options)
    : options_(options), maze_(checked(maze)), machine_(std::make_unique<Machine>(maze_, options_))
{
}

Simulation::~Simulation() = default;

SimTime Simulation::now() const { return machine_->now; }

void Simulation::runUntil(SimTime until) { machine_->runUntil(until); }

void Simulation::pcWrite(const uint8_t *bytes, size_t length) { machine_->uart.pcWrite(bytes, length); }

std::vector<uint8_t> Simulation::pcRead()
{
    std::vector<uint8_t> bytes;
    bytes.swap(machine_->toPc);
    return bytes;
}

void Simulation::setMode(RobotMode mode)
{
    if (mode == machine_->mode)
        return;
    machine_->mode = mode;
    control_mode_switch(&machine_->control, firmwareMode(mode), firmwareMs(machine_->now));
}

void Simulation::pressStart()
{
    Machine &m = *machine_;
    const bool startsMission = m.mode == RobotMode::Autonomous && control_state(&m.control) == CONTROL_MISSION_IDLE;
    control_start_button(&m.control, firmwareMs(m.now));
    if (startsMission && control_state(&m.control) != CONTROL_MISSION_IDLE)
        m.observer.startPressed(m.now);
}

void Simulation::reset()
{
    // The mode switch is a switch on the robot: a reset does not move it.
    SimulationOptions powerOn = options_;
    powerOn.mode = machine_->mode;
    machine_ = std::make_unique<Machine>(maze_, powerOn);
}

const World &Simulation::world() const { return machine_->world; }

RobotMode Simulation::mode() const { return machine_->mode; }

uint16_t Simulation::buzzerHz() const { return machine_->buzzerHz; }

int Simulation::missionState() const { return control_state(&machine_->control); }

const char *Simulation::missionStateName() const
{
    return control_mission_state_name(control_state(&machine_->control));
}

bool Simulation::missionStopped() const
{
    const control_mission_state state = control_state(&machine_->control);
    return state == CONTROL_MISSION_DONE || state == CONTROL_MISSION_ABORTED;
}

const MissionObserver &Simulation::mission() const { return machine_->observer; }

MissionReport Simulation::missionReport() const { return machine_->observer.report(machine_->world, machine_->stream); }

const PcStreamMonitor &Simulation::pcStream() const { return machine_->stream; }

SimulationCounters Simulation::counters() const
{
    const Machine &m = *machine_;
    SimulationCounters c;
    const I2cCounters &bus = m.bus.counters();
    c.busTransactions = bus.transactions;
    c.busArbitrations = bus.arbitrations;
    c.busNacks = bus.nacks;
    for (Unit unit : kAllUnits) {
        c.busDropped += m.bus.transmitter(unit).counters.dropped;
        c.busRejected += bus_transmit_rejected(&m.bus.transmitter(unit));
    }
    c.busLoad = m.now > 0 ? static_cast<double>(bus.busyTime) / static_cast<double>(m.now) : 0.0;
    c.uartOverflows = m.comm.counters.uart_overflows;
    c.bytesToPc = m.uart.bytesToPc();
    return c;
}

RobotSnapshot Simulation::snapshot() const
{
    const Machine &m = *machine_;
    RobotSnapshot snap;
    snap.at = m.now;
    snap.state = missionStateName();
    const control_coordinate position = control_position(&m.control);
    snap.position = {position.x, position.y};
    snap.heading = control_heading(&m.control);
    const uint16_t *mm = m.readings2015 ? m.distances2015.data() : sensor_unit_last_distances(&m.sensor);
    std::copy(mm, mm + RONNY_IR_COUNT, snap.distancesMm);
    snap.leftPwm = m.world.driveTrain().pwm(Wheel::Left);
    snap.rightPwm = m.world.driveTrain().pwm(Wheel::Right);
    return snap;
}

} // namespace ronny::sim
