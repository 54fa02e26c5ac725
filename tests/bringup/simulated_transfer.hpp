// Runs a calibration write or read (bringup/calibration_transfer.hpp)
// against the simulated robot's firmware cores: frames go in through the
// PC side of its serial link, read-backs are decoded from what comes out,
// and an answer overdue by the simulated clock is a timeout.
#ifndef RONNY_TESTS_BRINGUP_SIMULATED_TRANSFER_HPP
#define RONNY_TESTS_BRINGUP_SIMULATED_TRANSFER_HPP

#include "bringup/calibration_transfer.hpp"
#include "sim/simulation.hpp"

namespace ronny::bringup::testing {

// Until the sequence finishes or `limitS` simulated seconds pass; the
// simulated seconds it took.
double runWriteOnSimulation(ronny::sim::Simulation &simulation, CalibrationWrite &write, double limitS = 30.0);
double runReadOnSimulation(ronny::sim::Simulation &simulation, CalibrationRead &read, double limitS = 30.0);

} // namespace ronny::bringup::testing

#endif
