// Calibration files: what a bring-up found, saved beside the recordings and
// written to a robot later (docs/bring-up.md#calibration-files). Plain
// text, versioned, one field per line:
//
//   ronny_calibration 1                     ; the format's version, first
//   robot 2015-measured                     ; optional: what it was made for
//   control.rotation_units_per_degree 299
//   sensor.distance_per_tick 90
//
// ';' starts a comment (a whole line or the rest of one); blank lines are
// skipped. A field left out is not written to a robot. An unknown unit or
// field, a field given twice, a value that is no whole number or outside
// the firmware's range is a problem with its line number, every bad line
// listed, as the robot profile reader does.
#ifndef RONNY_BRINGUP_CALIBRATION_FILE_HPP
#define RONNY_BRINGUP_CALIBRATION_FILE_HPP

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "bringup/calibration_set.hpp"

namespace ronny::bringup {

constexpr int kCalibrationFileVersion = 1;
// A complete file is under 1 KiB; anything much larger is a wrong file.
constexpr std::size_t kMaxCalibrationFileBytes = 16 * 1024;

struct CalibrationFile {
    std::string robot; // empty when not named
    CalibrationSet values;
};

struct CalibrationProblem {
    int line = 0; // 1-based, comments included; 0 for the whole file
    std::string message;
};

struct CalibrationReadResult {
    std::optional<CalibrationFile> file; // only when there is no problem
    std::vector<CalibrationProblem> problems;
};

CalibrationReadResult parseCalibration(const std::string &text);
// Refuses directories, unreadable files and files above the limit with one
// problem that says why.
CalibrationReadResult readCalibrationFile(const std::string &path);

// The text of a file: the version line, the robot's name, then every known
// field in table order (control first).
std::string formatCalibration(const CalibrationFile &file);
// Writes the text to a new file beside it and renames it over `path`, so a
// failed write leaves the old file; false with *why set when it fails.
bool writeCalibrationFile(const std::string &path, const CalibrationFile &file, std::string *why);

// "FILE:3: ..." ("FILE: ..." without a line).
std::string describe(const CalibrationProblem &problem, const std::string &fileName);

} // namespace ronny::bringup

#endif
