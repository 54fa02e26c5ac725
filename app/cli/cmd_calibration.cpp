// `ronny calibration --port PATH [--baud N] [--save FILE | --write FILE]`:
// a robot's calibration over its serial port (docs/bring-up.md#calibration-files).
// Without --write it reads both units' blocks and prints them as a
// calibration file (with --save: writes that file too). --write FILE writes
// the file's fields one at a time, each with its read-back, reads the
// whole calibration again and compares: status 0 when the robot holds every
// value, 1 when it holds another or did not answer (each such field on
// stderr), 2 for bad arguments or a bad file (its lines on stderr).
#include <chrono>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "bringup/calibration_file.hpp"
#include "bringup/calibration_transfer.hpp"
#include "cli/help_argument.hpp"
#include "cli/output.hpp"
#include "cli/robot_port.hpp"
#include "cli/subcommand.hpp"

namespace ronny::cli {
namespace {

constexpr const char *kCalibrationUsage =
    "usage: ronny calibration --port PATH [--baud N] [--save FILE | --write FILE]\n"
    "  --port PATH   the robot's serial port (/dev/rfcomm0, or the path `ronny sim --pty` prints)\n"
    "  --baud N      its baud rate (default 115200)\n"
    "  --save FILE   also write what the robot holds to FILE (a calibration file)\n"
    "  --write FILE  write FILE's fields to the robot, read back and compare (status 1 on a mismatch)\n";

struct CalibrationArgs {
    std::string port;
    int baud = 115200;
    std::string save;
    std::string write;
};

std::optional<CalibrationArgs> calibrationArgsError(const std::string &why)
{
    std::fprintf(stderr, "ronny calibration: %s\n%s", why.c_str(), kCalibrationUsage);
    return std::nullopt;
}

std::optional<CalibrationArgs> parseCalibrationArgs(const std::vector<std::string> &args)
{
    CalibrationArgs parsed;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string &arg = args[i];
        if (arg != "--port" && arg != "--baud" && arg != "--save" && arg != "--write")
            return calibrationArgsError("unknown argument " + arg);
        if (i + 1 >= args.size())
            return calibrationArgsError(arg + " needs a value");
        const std::string &value = args[++i];
        if (arg == "--port") {
            parsed.port = value;
        } else if (arg == "--save") {
            parsed.save = value;
        } else if (arg == "--write") {
            parsed.write = value;
        } else {
            try {
                size_t used = 0;
                parsed.baud = std::stoi(value, &used);
                if (used != value.size() || parsed.baud <= 0)
                    throw std::invalid_argument(value);
            } catch (const std::exception &) {
                return calibrationArgsError("--baud must be a positive whole number, not \"" + value + "\"");
            }
        }
    }
    if (parsed.port.empty())
        return calibrationArgsError("--port PATH is missing");
    if (!parsed.save.empty() && !parsed.write.empty())
        return calibrationArgsError("--save and --write go one at a time");
    return parsed;
}

// Runs a write or a read on the port until it finishes: frames out, read-backs
// in, an answer overdue by kTransferTimeoutMs a timeout. False when the port failed.
template <typename Sequence> bool runCalibrationOnPort(RobotPort &port, Sequence &sequence)
{
    using Clock = std::chrono::steady_clock;
    ronny::Decoder decoder;
    auto askedAt = Clock::now();
    while (!sequence.finished()) {
        if (const auto frame = sequence.nextFrame()) {
            if (!port.write(*frame))
                return false;
            askedAt = Clock::now();
        }
        for (const auto &event : decoder.feed(port.read(10)))
            if (!event.isError)
                if (const auto readBack = bringup::readBackOf(event.message))
                    if (sequence.onReadBack(*readBack))
                        askedAt = Clock::now();
        if (Clock::now() - askedAt > std::chrono::milliseconds(bringup::kTransferTimeoutMs)) {
            sequence.onTimeout();
            askedAt = Clock::now();
        }
    }
    return true;
}

// Both blocks, or nothing after saying why.
std::optional<bringup::CalibrationRead> readRobotCalibration(RobotPort &port)
{
    bringup::CalibrationRead read;
    if (!runCalibrationOnPort(port, read)) {
        std::fprintf(stderr, "ronny calibration: %s\n", port.error().c_str());
        return std::nullopt;
    }
    if (!read.complete()) {
        std::fprintf(stderr, "ronny calibration: %s\n", read.failure().c_str());
        return std::nullopt;
    }
    return read;
}

int printRobotCalibration(RobotPort &port, const CalibrationArgs &args)
{
    const auto read = readRobotCalibration(port);
    if (!read)
        return 1;
    for (bringup::CalUnit unit : bringup::kCalUnits)
        writeOutf("; the %s unit's block: %s\n", bringup::calUnitName(unit),
                  ronny_calibration_status_name(static_cast<unsigned>(read->blockStatus(unit))));
    const bringup::CalibrationFile file{"", read->values()};
    writeOut(bringup::formatCalibration(file));
    std::string why;
    if (!args.save.empty() && !bringup::writeCalibrationFile(args.save, file, &why)) {
        finishOutput("calibration");
        std::fprintf(stderr, "ronny calibration: %s\n", why.c_str());
        return 1;
    }
    return finishOutput("calibration") ? 0 : 1;
}

int writeRobotCalibration(RobotPort &port, const CalibrationArgs &args)
{
    const auto read = bringup::readCalibrationFile(args.write);
    if (!read.file) {
        for (const auto &problem : read.problems)
            std::fprintf(stderr, "%s\n", bringup::describe(problem, args.write).c_str());
        return 2;
    }
    bringup::CalibrationWrite write(read.file->values);
    if (!runCalibrationOnPort(port, write)) {
        std::fprintf(stderr, "ronny calibration: %s\n", port.error().c_str());
        return 1;
    }
    std::vector<bringup::FieldMismatch> mismatches = write.mismatches();
    if (mismatches.empty()) {
        const auto back = readRobotCalibration(port);
        if (!back)
            return 1;
        mismatches = bringup::compareCalibration(read.file->values, back->values());
    }
    for (const auto &mismatch : mismatches)
        std::fprintf(stderr, "ronny calibration: %s\n", bringup::describe(mismatch).c_str());
    if (!mismatches.empty())
        return 1;
    writeOutf("wrote %d fields of %s; the robot holds every one\n", write.fieldTotal(), args.write.c_str());
    return finishOutput("calibration") ? 0 : 1;
}

} // namespace

int runCalibration(const std::vector<std::string> &args)
{
    if (const auto status = answerHelp(args, "calibration", kCalibrationUsage))
        return *status;
    const auto parsed = parseCalibrationArgs(args);
    if (!parsed)
        return 2;
    RobotPort port(parsed->port, parsed->baud);
    if (!port.ok()) {
        std::fprintf(stderr, "ronny calibration: %s\n", port.error().c_str());
        return 1;
    }
    return parsed->write.empty() ? printRobotCalibration(port, *parsed) : writeRobotCalibration(port, *parsed);
}

} // namespace ronny::cli
