#include "emu/emulated_robot.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <limits>

#include "sim/robot_geometry.hpp"

namespace ronny::emu {

const char *unitName(Unit unit)
{
    switch (unit) {
    case Unit::Control: return "control";
    case Unit::Sensor: return "sensor";
    case Unit::Comm: return "comm";
    }
    return "?";
}

uint32_t board::clockOf(Unit unit)
{
    switch (unit) {
    case Unit::Control: return kControlHz;
    case Unit::Sensor: return kSensorHz;
    case Unit::Comm: return kCommHz;
    }
    return kControlHz;
}

const std::string &EmulatorImages::of(Unit unit) const
{
    return unit == Unit::Control ? control : unit == Unit::Sensor ? sensor : comm;
}

namespace {
constexpr double kSupplyMillivolts = 5000.0;

double threadCpuSeconds()
{
    timespec now{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
    return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) * 1e-9;
}

// The middle of an ADC code's voltage span, so the chip reads that code back.
double millivoltsForCode(uint16_t code) { return (code + 0.5) * kSupplyMillivolts / 1024.0; }
} // namespace

EmulatedRobot::EmulatedRobot(const sim::Maze &maze, const EmulatorImages &images, const EmulatorOptions &options)
    : options_(options), world_(std::make_unique<sim::World>(maze, options.seed, options.world)),
      observer_(std::make_unique<sim::MissionObserver>(maze)), monitor_(wire_), mode_(options.mode)
{
    std::array<ElfImage, kUnitCount> loaded;
    std::array<EepromFile, kUnitCount> eeproms;
    for (Unit unit : kUnits) { // every image and EEPROM file is checked before anything runs
        loaded[index(unit)] = loadElfImage(images.of(unit), mega::kDeviceName);
        if (!options.eepromDir.empty())
            eeproms[index(unit)] = EepromFile::open(options.eepromDir + "/" + unitName(unit) + ".eeprom");
    }
    for (Unit unit : kUnits) {
        chips_[index(unit)] = std::make_unique<Chip>(unitName(unit), loaded[index(unit)], board::clockOf(unit));
        chips_[index(unit)]->countInstructions(options.countInstructions);
        chips_[index(unit)]->skipIdleLoops(options.skipIdleLoops);
        AnalogBoard analog;
        analog.adcInput = [this, unit](int channel) { return analogInput(unit, channel); };
        peripherals_[index(unit)] = std::make_unique<ChipPeripherals>(*chips_[index(unit)], wire_, *this, analog,
                                                                      std::move(eeproms[index(unit)]));
    }
    connectWorld();
    events_.schedule(kPhysicsStep, [this] { physicsStep(); });
}

EmulatedRobot::~EmulatedRobot() = default;

void EmulatedRobot::connectWorld()
{
    Chip &control = chip(Unit::Control), &sensor = chip(Unit::Sensor), &comm = chip(Unit::Comm);
    Gpio &controlPins = peripherals(Unit::Control).gpio;
    Gpio &sensorPins = peripherals(Unit::Sensor).gpio;
    Gpio &commPins = peripherals(Unit::Comm).gpio;

    controlPins.drive(board::kStartButton, startButtonLevel(false) ? Drive::High : Drive::Low);
    controlPins.drive(board::kModeSwitch, mode_ == SwitchPosition::Autonomous ? Drive::High : Drive::Low);
    leftMotor_ = std::make_unique<DutyMeter>(control, controlPins, board::kLeftMotorPwm, board::kLeftMotorDirection, true);
    rightMotor_ =
        std::make_unique<DutyMeter>(control, controlPins, board::kRightMotorPwm, board::kRightMotorDirection, true);
    claw_ = std::make_unique<PulseMeter>(control, controlPins, board::kClawServo, [this](SimTime width, SimTime) {
        world_->setClawOpen(width < board::kClawThreshold);
    });

    reference_ = std::make_unique<DutyMeter>(sensor, sensorPins, board::kReferencePwm);
    connectEncoders();
    peripherals(Unit::Sensor)
        .comparator.setInputs(world_->reflectanceVolts() * kSupplyMillivolts, world_->referenceVolts() * kSupplyMillivolts);

    serial_ = std::make_unique<PcSerialLine>(comm, commPins, kRxd0, kTxd0, board::kPcBaud);
}

// The connector's pins: WHEEL_ENC_L is INT0/PB0, WHEEL_ENC_R INT1/PB1.
// Channel B's sense belongs to the connector (the 2015 code's quadrature
// rule, firmware quadrature.h): low at a forward rise on WHEEL_ENC_L.
void EmulatedRobot::connectEncoders()
{
    Chip &sensor = chip(Unit::Sensor);
    Gpio &sensorPins = peripherals(Unit::Sensor).gpio;
    const sim::RobotProfile &robot = world_->robot();
    for (sensor_encoder connector : {SENSOR_ENCODER_L, SENSOR_ENCODER_R}) {
        const bool onInt0 = connector == SENSOR_ENCODER_L;
        const sim::Wheel wheel = robot.encoderOf(sim::Wheel::Left) == connector ? sim::Wheel::Left : sim::Wheel::Right;
        wheelEncoder_[static_cast<size_t>(wheel)] = std::make_unique<EncoderSignals>(
            sensor, sensorPins, onInt0 ? board::kInt0EncoderA : board::kInt1EncoderA,
            onInt0 ? board::kInt0EncoderB : board::kInt1EncoderB, onInt0, robot.mmPerTickOf(wheel));
    }
}

// PD0's level: the profile says which level a press gives.
bool EmulatedRobot::startButtonLevel(bool pressed) const { return pressed == world_->robot().startPressedHigh; }

double EmulatedRobot::analogInput(Unit unit, int channel)
{
    if (unit != Unit::Sensor)
        return 0.0;
    if (channel >= board::kFirstIrChannel && channel < board::kFirstIrChannel + RONNY_IR_COUNT) {
        if (!irFresh_) {
            irAdc_ = world_->irAdcChannels(); // as the profile's harness wires them
            irFresh_ = true;
        }
        return millivoltsForCode(irAdc_[static_cast<size_t>(channel - board::kFirstIrChannel)]);
    }
    if (channel == board::kReflectanceChannel) {
        if (!reflectanceFresh_) {
            reflectanceAdc_ = world_->reflectanceAdc();
            reflectanceFresh_ = true;
        }
        // The world gives the reflectance as a share of 5 V in 1023 steps.
        return reflectanceAdc_ * kSupplyMillivolts / 1023.0;
    }
    return 0.0;
}

void EmulatedRobot::physicsStep()
{
    const SimTime t = now_;
    const auto pwm = [](double duty) { return static_cast<int>(std::lround(duty * sim::kPwmFull)); };
    world_->setMotorPwm(sim::Wheel::Left, pwm(leftMotor_->take(t)));
    world_->setMotorPwm(sim::Wheel::Right, pwm(rightMotor_->take(t)));
    // The world takes the reference as the timer's compare value: (OCR + 1) / 256 of 5 V.
    const long compare = std::lround(reference_->take(t) * 256.0) - 1;
    world_->setReferenceDuty(static_cast<uint8_t>(std::clamp(compare, 0L, 255L)));

    const sim::DriveTrain &drive = world_->driveTrain();
    const double left0 = drive.travelledMm(sim::Wheel::Left), right0 = drive.travelledMm(sim::Wheel::Right);
    edges_.clear();
    world_->step(sim::seconds(kPhysicsStep), edges_);
    wheelEncoder_[0]->move(left0, drive.travelledMm(sim::Wheel::Left), t, t + kPhysicsStep);
    wheelEncoder_[1]->move(right0, drive.travelledMm(sim::Wheel::Right), t, t + kPhysicsStep);
    peripherals(Unit::Sensor)
        .comparator.setInputs(world_->reflectanceVolts() * kSupplyMillivolts, world_->referenceVolts() * kSupplyMillivolts);
    observer_->update(t, *world_);
    irFresh_ = reflectanceFresh_ = false;
    events_.schedule(t + kPhysicsStep, [this] { physicsStep(); });
}

void EmulatedRobot::atBusTime(SimTime at, std::function<void()> action)
{
    events_.schedule(std::max(at, now_), std::move(action));
}

void EmulatedRobot::runChips(SimTime until)
{
    for (size_t i = 0; i < chips_.size(); ++i) {
        if (options_.timeEachUnit) {
            const auto begin = std::chrono::steady_clock::now();
            chips_[i]->runUntil(until);
            wall_[i] += std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        } else {
            chips_[i]->runUntil(until);
        }
        crashed_ = crashed_ || chips_[i]->crashed();
    }
}

// While every chip sleeps and the bus is idle, nothing changes until a
// chip's next event: the end of the first slice (of those that follow
// `sliceEnd`, `slice` apart) in which one comes due. Running the chips up
// to there at once leaves them as the slices one by one would have (each
// would only have moved the sleeping chips' clocks).
SimTime EmulatedRobot::endOfSleep(SimTime sliceEnd, SimTime slice) const
{
    for (const auto &chip : chips_) {
        if (!chip->asleep() && !chip->inIdleLoop())
            return sliceEnd;
    }
    SimTime wake = std::numeric_limits<SimTime>::max();
    for (const auto &chip : chips_)
        wake = std::min(wake, chip->nextWakeTime());
    if (wake <= sliceEnd)
        return sliceEnd;
    if (wake == std::numeric_limits<SimTime>::max())
        return wake;
    const SimTime slices = (wake - sliceEnd + slice - 1) / slice;
    return sliceEnd + slices * slice;
}

void EmulatedRobot::runUntil(SimTime until)
{
    const auto begin = std::chrono::steady_clock::now();
    const double cpuBegin = threadCpuSeconds();
    while (now_ < until && !crashed_) {
        const bool busBusy = monitor_.inTransfer() || !wire_.scl() || !wire_.sda();
        const SimTime slice = busBusy ? options_.quantum : options_.idleQuantum;
        SimTime sliceEnd = now_ + slice;
        if (!busBusy && options_.skipSleep)
            sliceEnd = endOfSleep(sliceEnd, slice);
        const SimTime next = std::min({until, events_.next(), sliceEnd});
        runChips(next);
        ++steps_;
        now_ = next;
        events_.runDue(now_);
    }
    // Whoever looks at the chips now sees their CPUs as they are.
    for (const auto &chip : chips_)
        chip->settle();
    wallTotal_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    cpuTotal_ += threadCpuSeconds() - cpuBegin;
}

double EmulatedRobot::wallSeconds(Unit unit) const { return wall_[index(unit)]; }

std::optional<Crash> EmulatedRobot::crash() const
{
    std::optional<Crash> first;
    for (const auto &chip : chips_) {
        if (chip->crash() && (!first || chip->crash()->at < first->at))
            first = chip->crash();
    }
    return first;
}

size_t EmulatedRobot::pcWrite(const uint8_t *bytes, size_t length) { return serial_->write(bytes, length, now_); }

std::vector<SerialByte> EmulatedRobot::pcReadTimed()
{
    std::vector<SerialByte> bytes = serial_->read();
    for (const SerialByte &byte : bytes)
        stream_.feed(&byte.value, 1, byte.at);
    return bytes;
}

std::vector<uint8_t> EmulatedRobot::pcRead()
{
    std::vector<uint8_t> values;
    for (const SerialByte &byte : pcReadTimed())
        values.push_back(byte.value);
    return values;
}

void EmulatedRobot::setMode(SwitchPosition mode)
{
    mode_ = mode;
    peripherals(Unit::Control)
        .gpio.drive(board::kModeSwitch, mode == SwitchPosition::Autonomous ? Drive::High : Drive::Low);
}

void EmulatedRobot::pressStart(SimTime holdFor)
{
    const auto level = [this](bool pressed) { return startButtonLevel(pressed) ? Drive::High : Drive::Low; };
    peripherals(Unit::Control).gpio.drive(board::kStartButton, level(true));
    at(now_ + holdFor, [this, level] { peripherals(Unit::Control).gpio.drive(board::kStartButton, level(false)); });
    if (mode_ == SwitchPosition::Autonomous)
        observer_->startPressed(now_);
}

sim::MissionReport EmulatedRobot::missionReport() const { return observer_->report(*world_, stream_); }

} // namespace ronny::emu
