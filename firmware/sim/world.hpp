// The simulated physical world: the maze, the robot body with its drive
// train, the sensors as the chips see them (ADC values, encoder edges, the
// comparator level), the claw and the package. No firmware here: the
// Simulation feeds this world's outputs to the firmware cores and the
// cores' outputs back into it.
#ifndef RONNY_SIM_WORLD_HPP
#define RONNY_SIM_WORLD_HPP

#include <array>
#include <cstdint>
#include <vector>

#include "sim/drive_train.hpp"
#include "sim/ir_adc_model.hpp"
#include "sim/lag_blend.hpp"
#include "sim/maze.hpp"
#include "sim/package.hpp"
#include "sim/plane.hpp"
#include "sim/random.hpp"
#include "sim/robot_profile.hpp"
#include "sim/tape_layout.hpp"

namespace ronny::sim {

struct WorldOptions {
    WorldOptions() = default;
    // The nominal robot with another motor mismatch (RobotProfile::motorMismatch).
    WorldOptions(double motorMismatch, double noiseScale) : irNoiseScale(noiseScale)
    {
        robot.motorMismatch = motorMismatch;
    }

    // The robot's physical facts (sim/robot_profile.hpp; the nominal one by
    // default).
    RobotProfile robot;
    // Multiplies the IR noise (0 = exact readings, for tests).
    double irNoiseScale = 1.0;
};

// Voltages of the reflectance sensor as fractions of 5 V.
constexpr double kFloorReflectanceVolts = 0.10;
constexpr double kTapeReflectanceVolts = 0.80;
// The reference's RC low-pass (4.7 kOhm, 100 uF, 2015 system section 7.3).
constexpr double kReferenceTimeConstantS = 0.47;

class World {
public:
    // The maze must pass checkMaze. The robot starts at the centre of the
    // start area facing the entrance, claw closed and empty.
    World(const Maze &maze, uint64_t seed, const WorldOptions &options = {});

    // ---- Inputs from the firmware.
    void setMotorPwm(Wheel wheel, int signedPwm) { drive_.setPwm(wheel, signedPwm); }
    void setClawOpen(bool open);
    void setReferenceDuty(uint8_t duty) { referenceDuty_ = duty; }

    // ---- Time: moves the robot by dt, appending the encoder edges it makes.
    void step(double dtS, std::vector<EncoderEdge> &edges);

    // ---- Sensors as the sensor unit reads them (each call draws new noise).
    // The IR sensors' ADC values in 0x40 order (sensor by sensor).
    std::array<uint16_t, RONNY_IR_COUNT> irAdc();
    // The same by ADC channel (ADC0..ADC4) as the profile's harness wires
    // them: what the sensor unit's converter reads on each channel.
    std::array<uint16_t, RONNY_IR_COUNT> irAdcChannels();
    uint16_t reflectanceAdc();
    // The comparator: sensor voltage above the (filtered) reference.
    bool comparatorAboveReference() const;
    // The two comparator inputs without noise, fractions of 5 V: the tape
    // sensor's voltage and the RC-filtered reference.
    double reflectanceVolts() const;
    double referenceVolts() const { return referenceVolts_; }

    // ---- Observations.
    const Maze &maze() const { return maze_; }
    const Pose &pose() const { return pose_; }
    Square square() const { return squareAt(pose_.position); }
    double trueDistanceMm(ronny_ir_sensor sensor) const;
    bool onTape() const;
    int collisions() const { return collisions_; }
    bool inContact() const { return inContact_; }
    bool clawOpen() const { return clawOpen_; }
    Point clawPoint() const;
    const Package &package() const { return package_; }
    const DriveTrain &driveTrain() const { return drive_; }
    const RobotProfile &robot() const { return options_.robot; }
    const TapeLayout &tape() const { return tape_; }
    double speedMmPerS() const;

private:
    bool overlapsWall(Point centre) const;
    const HeadingTrig &heading() const;
    double referenceFraction() const; // the reference PWM's mean, fraction of 5 V

    Maze maze_;
    WorldOptions options_;
    DriveTrain drive_;
    double wheelTrackMm_; // the profile's
    TapeLayout tape_;
    IrAdcModel irModel_;
    Random irNoise_;
    Random reflectanceNoise_;
    Pose pose_;
    mutable HeadingTrig heading_; // of pose_.heading once asked: heading()
    LagBlend referenceLag_{kReferenceTimeConstantS};
    Package package_;
    bool clawOpen_ = false;
    uint8_t referenceDuty_ = 128;
    double referenceVolts_; // filtered, fraction of 5 V
    int collisions_ = 0;
    bool inContact_ = false;
};

} // namespace ronny::sim

#endif
