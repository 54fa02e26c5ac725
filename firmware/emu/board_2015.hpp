// How the 2015 robot's boards connect the three chips to the world (2015
// system section 11; docs/emulator.md has the same table): which pin
// carries which signal, at which level. This is
// the wiring the emulated robot uses, independent of what any image
// assumes, so an image that drives the wrong pin or polarity shows it.
#ifndef RONNY_EMU_BOARD_2015_HPP
#define RONNY_EMU_BOARD_2015_HPP

#include <cstdint>

#include "emu/gpio.hpp"
#include "sim/sim_time.hpp"

namespace ronny::emu {

enum class Unit { Control = 0, Sensor = 1, Comm = 2 };
constexpr int kUnitCount = 3;
constexpr Unit kUnits[kUnitCount] = {Unit::Control, Unit::Sensor, Unit::Comm};
const char *unitName(Unit unit); // "control", "sensor", "comm"

namespace board {

// Clocks (the crystals).
constexpr uint32_t kControlHz = 20000000;
constexpr uint32_t kSensorHz = 20000000;
constexpr uint32_t kCommHz = 18432000;
uint32_t clockOf(Unit unit);

// ---- Control unit.
constexpr Pin kLeftMotorPwm = pins::pb(3);        // OC0A
constexpr Pin kRightMotorPwm = pins::pb(4);       // OC0B
constexpr Pin kLeftMotorDirection = pins::pb(0);  // high = forward
constexpr Pin kRightMotorDirection = pins::pb(1); // high = forward
constexpr Pin kClawServo = pins::pd(7);           // OC2A: the pulse width sets the claw
constexpr Pin kStartButton = pins::pd(0);         // nominally idle high, low while pressed
constexpr Pin kModeSwitch = pins::pd(3);          // high = autonomous
constexpr Pin kGreenLed = pins::pd(1);            // high = lit
constexpr Pin kRedLed = pins::pd(2);
// A pulse shorter than this opens the claw, a longer one closes it
// (the middle of the 2015 positions: open 960 us, closed 1664 us).
constexpr sim::SimTime kClawThreshold = 1312 * sim::kMicrosecond;
// How long pressStart() holds the button down.
constexpr sim::SimTime kButtonPress = 100 * sim::kMillisecond;

// ---- Sensor unit.
// ADC0..ADC4: the IR sensors in the order of message 0x40 (left rear, left
// front, right front, right rear, front); ADC5 and AIN0 the reflectance
// sensor; AIN1 the reference, PB4 (OC0B) filtered by 4.7 kOhm / 100 uF.
constexpr int kFirstIrChannel = 0;
constexpr int kReflectanceChannel = 5;
constexpr Pin kReferencePwm = pins::pb(4);
// Encoders: channel A on INT0/INT1 (rising edges counted), channel B on
// PB0/PB1. The pair is crossed relative to the motor naming: the INT0/PB0
// encoder turns with the right wheel (the OC0B motor), the INT1/PB1 encoder
// with the left one. Driving forward, B reads low at a rising edge of A on
// the INT0 encoder and high on the INT1 encoder.
constexpr Pin kInt0EncoderA = pins::pd(2);
constexpr Pin kInt0EncoderB = pins::pb(0);
constexpr Pin kInt1EncoderA = pins::pd(3);
constexpr Pin kInt1EncoderB = pins::pb(1);

// ---- Communication unit.
constexpr Pin kBuzzer = pins::pd(5); // OC1A
constexpr uint32_t kPcBaud = 115200; // the Bluetooth module's serial side, 8N1

} // namespace board
} // namespace ronny::emu

#endif
