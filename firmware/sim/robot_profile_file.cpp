#include "sim/robot_profile_file.hpp"

#include <charconv>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "sim/bounded_text_file.hpp"

namespace ronny::sim {

std::string describe(const ProfileProblem &problem, const std::string &fileName)
{
    if (problem.line == 0)
        return fileName + ": " + problem.message;
    return fileName + ":" + std::to_string(problem.line) + ": " + problem.message;
}

namespace {

// One line's words after its key, and where its problem goes.
struct ProfileLine {
    int number;
    std::string key;
    std::vector<std::string> values;
};

// Thrown inside the parser only: one line's problem.
struct LineProblem {
    std::string message;
};

std::vector<std::string> wordsOf(const std::string &line)
{
    std::istringstream in(line.substr(0, line.find(';')));
    std::vector<std::string> words;
    for (std::string word; in >> word;)
        words.push_back(word);
    return words;
}

double numberIn(const std::string &word, double lowest, double highest, const char *what)
{
    double value = 0.0;
    const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (error != std::errc() || end != word.data() + word.size() || !std::isfinite(value))
        throw LineProblem{std::string(what) + " must be a number, not \"" + word + "\""};
    if (!(value >= lowest && value <= highest)) {
        std::ostringstream why;
        why << what << " " << word << " is outside " << lowest << " .. " << highest;
        throw LineProblem{why.str()};
    }
    return value;
}

void expectValues(const ProfileLine &line, size_t count, const char *form)
{
    if (line.values.size() != count)
        throw LineProblem{line.key + " takes " + std::to_string(count) + (count == 1 ? " value" : " values") +
                          ": " + line.key + " " + form};
}

// One of two words: true for `second`.
bool choice(const ProfileLine &line, const char *first, const char *second)
{
    const std::string form = std::string(first) + "|" + second;
    expectValues(line, 1, form.c_str());
    if (line.values[0] != first && line.values[0] != second)
        throw LineProblem{line.key + " is " + form + ", not \"" + line.values[0] + "\""};
    return line.values[0] == second;
}

// The IR sensors by the names of their 0x40 fields.
const std::map<std::string, ronny_ir_sensor> &irSensorNames()
{
    static const std::map<std::string, ronny_ir_sensor> names = {
        {"left_rear", RONNY_IR_LEFT_REAR},   {"left_front", RONNY_IR_LEFT_FRONT}, {"right_front", RONNY_IR_RIGHT_FRONT},
        {"right_rear", RONNY_IR_RIGHT_REAR}, {"front", RONNY_IR_FRONT}};
    return names;
}

void readIrSpread(const ProfileLine &line, RobotProfile &profile, std::set<std::string> &seen)
{
    expectValues(line, 3, "SENSOR OFFSET_MM SCALE");
    const auto sensor = irSensorNames().find(line.values[0]);
    if (sensor == irSensorNames().end())
        throw LineProblem{"no IR sensor \"" + line.values[0] +
                          "\" (left_rear, left_front, right_front, right_rear or front)"};
    if (!seen.insert("ir_spread " + line.values[0]).second)
        throw LineProblem{"ir_spread " + line.values[0] + " is given twice"};
    IrSpread &spread = profile.irSpread[static_cast<size_t>(sensor->second)];
    spread.offsetMm = numberIn(line.values[1], -200.0, 200.0, "the offset (mm)");
    spread.scale = numberIn(line.values[2], 0.5, 2.0, "the scale");
}

using KeyReader = std::function<void(const ProfileLine &, RobotProfile &)>;

const std::map<std::string, KeyReader> &keyReaders()
{
    static const std::map<std::string, KeyReader> readers = {
        {"name",
         [](const ProfileLine &line, RobotProfile &p) {
             expectValues(line, 1, "NAME");
             p.name = line.values[0];
         }},
        {"degrees_per_rotation_unit",
         [](const ProfileLine &line, RobotProfile &p) {
             expectValues(line, 1, "DEGREES");
             p.degreesPerRotationUnit = numberIn(line.values[0], 0.5, 2.0, "degrees_per_rotation_unit");
         }},
        {"motor_lag_ms",
         [](const ProfileLine &line, RobotProfile &p) {
             expectValues(line, 1, "MILLISECONDS");
             p.motorLagS = numberIn(line.values[0], 1.0, 500.0, "motor_lag_ms") / 1000.0;
         }},
        {"motor_mismatch",
         [](const ProfileLine &line, RobotProfile &p) {
             expectValues(line, 1, "FRACTION");
             p.motorMismatch = numberIn(line.values[0], -0.5, 0.5, "motor_mismatch");
         }},
        {"mm_per_tick",
         [](const ProfileLine &line, RobotProfile &p) {
             expectValues(line, 2, "LEFT_MM RIGHT_MM");
             p.mmPerTick[0] = numberIn(line.values[0], 0.2, 3.0, "the left wheel's mm per tick");
             p.mmPerTick[1] = numberIn(line.values[1], 0.2, 3.0, "the right wheel's mm per tick");
         }},
        {"right_front_adc",
         [](const ProfileLine &line, RobotProfile &p) { p.rightFrontOnAdc3 = choice(line, "2", "3"); }},
        {"encoders", [](const ProfileLine &line, RobotProfile &p) { p.encodersCrossed = choice(line, "straight", "crossed"); }},
        {"start_button_pressed",
         [](const ProfileLine &line, RobotProfile &p) { p.startPressedHigh = choice(line, "low", "high"); }},
    };
    return readers;
}

void readLine(const ProfileLine &line, RobotProfile &profile, std::set<std::string> &seen)
{
    if (line.key == "ir_spread") {
        readIrSpread(line, profile, seen);
        return;
    }
    const auto reader = keyReaders().find(line.key);
    if (reader == keyReaders().end())
        throw LineProblem{"unknown key \"" + line.key + "\" (docs/robot-profiles.md lists the keys)"};
    if (!seen.insert(line.key).second)
        throw LineProblem{line.key + " is given twice"};
    reader->second(line, profile);
}

} // namespace

ProfileReadResult parseRobotProfile(const std::string &text)
{
    ProfileReadResult result;
    RobotProfile profile;
    std::set<std::string> seen;
    std::istringstream in(text);
    int number = 0;
    for (std::string raw; std::getline(in, raw);) {
        ++number;
        if (raw.find('\0') != std::string::npos) {
            result.problems.push_back({number, "a NUL byte: this is not a text file"});
            break;
        }
        std::vector<std::string> words = wordsOf(raw);
        if (words.empty())
            continue;
        ProfileLine line{number, words.front(), std::vector<std::string>(words.begin() + 1, words.end())};
        try {
            readLine(line, profile, seen);
        } catch (const LineProblem &problem) {
            result.problems.push_back({number, problem.message});
        }
    }
    if (result.problems.empty() && seen.empty())
        result.problems.push_back({0, "no profile key in the file (docs/robot-profiles.md lists the keys)"});
    if (result.problems.empty())
        result.profile = profile;
    return result;
}

ProfileReadResult readRobotProfileFile(const std::string &path)
{
    std::string why;
    const auto text = readBoundedTextFile(path, kMaxProfileFileBytes, "a robot profile", &why);
    if (!text) {
        ProfileReadResult refused;
        refused.problems.push_back({0, why});
        return refused;
    }
    return parseRobotProfile(*text);
}

} // namespace ronny::sim
