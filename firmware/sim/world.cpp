#include "sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/robot_geometry.hpp"

namespace ronny::sim {

namespace {

// Contact ends only once the body is this far clear of the wall, so a robot
// scraping along a wall is one collision, not one per time step.
constexpr double kContactReleaseMm = 2.0;
// Farther than any sensor can see.
constexpr double kRayLimitMm = 8000.0;

enum : uint64_t { kIrNoiseStream = 1, kReflectanceNoiseStream = 2 };

Pose startPose(const Maze &maze)
{
    const auto start = maze.start();
    const auto entrance = maze.entrance();
    if (!start || !entrance)
        throw std::invalid_argument("the maze needs one start area with one entrance");
    Pose pose;
    pose.position = squareCentre(*start);
    pose.heading = std::atan2(entrance->row - start->row, entrance->col - start->col);
    return pose;
}

} // namespace

World::World(const Maze &maze, uint64_t seed, const WorldOptions &options)
    : maze_(maze), options_(options), drive_(options.robot),
      wheelTrackMm_(options.robot.wheelTrackMm()), tape_(maze),
      irNoise_(Random::derived(seed, kIrNoiseStream)),
      reflectanceNoise_(Random::derived(seed, kReflectanceNoiseStream)), pose_(startPose(maze)),
      referenceVolts_(referenceFraction())
{
}

void World::setClawOpen(bool open)
{
    if (open == clawOpen_)
        return;
    clawOpen_ = open;
    if (open) {
        package_.clawOpened(clawPoint());
    } else {
        const auto start = maze_.start();
        package_.clawClosed(clawPoint(), start && squareAt(clawPoint()) == *start);
    }
}

Point World::clawPoint() const { return robotPoint(pose_.position, heading(), kClawForwardMm, 0.0); }

bool World::overlapsWall(Point centre) const
{
    return distanceToWalls(maze_, centre, kBodyRadiusMm) < kBodyRadiusMm;
}

void World::step(double dtS, std::vector<EncoderEdge> &edges)
{
    drive_.accelerate(dtS);
    const double left = drive_.speedMmPerS(Wheel::Left) * dtS;
    const double right = drive_.speedMmPerS(Wheel::Right) * dtS;
    const double forward = (left + right) / 2.0;
    // The wheels' contact points are the profile's track apart (nominally
    // kWheelTrackMm, robot_geometry.hpp).
    const double turn = (left - right) / wheelTrackMm_; // > 0: clockwise as drawn
    Pose next = pose_;
    // Driving straight, the heading's cosine and sine serve again.
    const double midHeading = pose_.heading + turn / 2.0;
    const HeadingTrig mid = heading_.holds(midHeading) ? heading_ : HeadingTrig::of(midHeading);
    next.position.x += forward * mid.cos;
    next.position.y += forward * mid.sin;
    // remainder() returns an angle within [-pi, pi] unchanged, exactly.
    const double turned = pose_.heading + turn;
    next.heading = std::abs(turned) <= kPi ? turned : std::remainder(turned, 2.0 * kPi);

    if (overlapsWall(next.position)) {
        if (!inContact_)
            ++collisions_;
        inContact_ = true;
        drive_.stall();
    } else {
        pose_ = next;
        drive_.roll(left, right, edges);
        if (inContact_ &&
            distanceToWalls(maze_, pose_.position, kBodyRadiusMm + kContactReleaseMm) >
                kBodyRadiusMm + kContactReleaseMm)
            inContact_ = false;
    }
    const double blend = referenceLag_.forStep(dtS);
    referenceVolts_ += (referenceFraction() - referenceVolts_) * blend;
}

double World::trueDistanceMm(ronny_ir_sensor sensor) const
{
    const SensorMount &mount = kIrMounts[sensor];
    const Point origin = robotPoint(pose_.position, heading(), mount.forwardMm, mount.leftMm);
    // A mount angle to the left turns against the heading's (clockwise) sense.
    return castRay(maze_, origin, pose_.heading - mount.angle, kRayLimitMm);
}

std::array<uint16_t, RONNY_IR_COUNT> World::irAdc()
{
    std::array<uint16_t, RONNY_IR_COUNT> adc{};
    for (int i = 0; i < RONNY_IR_COUNT; ++i) {
        const auto sensor = static_cast<ronny_ir_sensor>(i);
        const ir_model model = ir_model_of_sensor(sensor);
        const double noise = irNoise_.normal(irNoiseSigmaMm(model) * options_.irNoiseScale);
        // Where this sensor's output sits on the nominal curve (the profile's spread).
        const IrSpread &spread = options_.robot.irSpread[static_cast<size_t>(i)];
        const double onCurveMm = spread.offsetMm + spread.scale * trueDistanceMm(sensor);
        adc[static_cast<size_t>(i)] = irModel_.adcFor(model, onCurveMm + noise);
    }
    return adc;
}

std::array<uint16_t, RONNY_IR_COUNT> World::irAdcChannels()
{
    const std::array<uint16_t, RONNY_IR_COUNT> bySensor = irAdc();
    std::array<uint16_t, RONNY_IR_COUNT> byChannel{};
    for (int i = 0; i < RONNY_IR_COUNT; ++i) {
        const int channel = options_.robot.adcChannelOf(static_cast<ronny_ir_sensor>(i));
        byChannel[static_cast<size_t>(channel)] = bySensor[static_cast<size_t>(i)];
    }
    return byChannel;
}

// Fast PWM with the output set at BOTTOM and cleared after a match with
// the duty byte: high for duty + 1 of 256 counts.
double World::referenceFraction() const { return (referenceDuty_ + 1.0) / 256.0; }

const HeadingTrig &World::heading() const
{
    if (!heading_.holds(pose_.heading))
        heading_ = HeadingTrig::of(pose_.heading);
    return heading_;
}

bool World::onTape() const
{
    // Asked at every step: far from every strip, the sensor's point needs
    // no placing (and no sincos).
    if (!tape_.near(pose_.position, std::abs(kReflectanceForwardMm)))
        return false;
    return tape_.onTape(robotPoint(pose_.position, heading(), kReflectanceForwardMm, 0.0));
}

double World::reflectanceVolts() const { return onTape() ? kTapeReflectanceVolts : kFloorReflectanceVolts; }

uint16_t World::reflectanceAdc()
{
    const double volts = reflectanceVolts() + reflectanceNoise_.normal(0.005);
    return static_cast<uint16_t>(std::lround(std::clamp(volts, 0.0, 1.0) * 1023.0));
}

bool World::comparatorAboveReference() const { return reflectanceVolts() > referenceVolts_; }

double World::speedMmPerS() const
{
    return (drive_.speedMmPerS(Wheel::Left) + drive_.speedMmPerS(Wheel::Right)) / 2.0;
}

} // namespace ronny::sim
