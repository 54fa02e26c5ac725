#include "bringup/calibration_file.hpp"

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "protocol/ronny_message.hpp"
#include "sim/bounded_text_file.hpp"

namespace ronny::bringup {

std::string describe(const CalibrationProblem &problem, const std::string &fileName)
{
    if (problem.line == 0)
        return fileName + ": " + problem.message;
    return fileName + ":" + std::to_string(problem.line) + ": " + problem.message;
}

namespace {

std::vector<std::string> calibrationWordsOf(const std::string &line)
{
    std::istringstream in(line.substr(0, line.find(';')));
    std::vector<std::string> words;
    for (std::string word; in >> word;)
        words.push_back(word);
    return words;
}

std::optional<int> wholeNumber(const std::string &word)
{
    int value = 0;
    const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (error != std::errc() || end != word.data() + word.size())
        return std::nullopt;
    return value;
}

// "control.motor_trim" -> the field, or a problem.
std::optional<FieldRef> fieldOfKey(const std::string &key, std::string *why)
{
    const auto dot = key.find('.');
    const std::string unitName = key.substr(0, dot);
    CalUnit unit = CalUnit::Control;
    if (unitName == "sensor")
        unit = CalUnit::Sensor;
    else if (unitName != "control" || dot == std::string::npos) {
        *why = "\"" + key + "\" is neither control.FIELD nor sensor.FIELD";
        return std::nullopt;
    }
    const int field = ronny::calibrationFieldByName(moduleOf(unit), key.substr(dot + 1));
    if (field < 1) {
        *why = "the " + unitName + " unit has no calibration field \"" + key.substr(dot + 1) + "\"";
        return std::nullopt;
    }
    return FieldRef{unit, field};
}

// The first line that is not a comment: "ronny_calibration 1".
std::optional<std::string> versionProblem(const std::vector<std::string> &words)
{
    if (words.size() != 2 || words[0] != "ronny_calibration")
        return "a calibration file starts with \"ronny_calibration " + std::to_string(kCalibrationFileVersion) + "\"";
    const auto version = wholeNumber(words[1]);
    if (version != kCalibrationFileVersion)
        return "version " + words[1] + " is not known (this program reads version " +
               std::to_string(kCalibrationFileVersion) + ")";
    return std::nullopt;
}

// One "unit.field value" line into `file`, or its problem.
std::optional<std::string> readFieldLine(const std::vector<std::string> &words, CalibrationFile &file)
{
    std::string why;
    const auto ref = fieldOfKey(words[0], &why);
    if (!ref)
        return why;
    if (words.size() != 2)
        return words[0] + " takes one value: " + words[0] + " NUMBER";
    const auto value = wholeNumber(words[1]);
    if (!value)
        return words[0] + " must be a whole number, not \"" + words[1] + "\"";
    const FieldRange range = fieldRange(ref->unit, ref->field);
    if (!range.contains(*value))
        return words[0] + " " + words[1] + " is outside " + std::to_string(range.low) + " .. " +
               std::to_string(range.high);
    if (file.values.value(*ref))
        return words[0] + " is given twice";
    file.values.set(ref->unit, ref->field, *value);
    return std::nullopt;
}

} // namespace

CalibrationReadResult parseCalibration(const std::string &text)
{
    CalibrationReadResult result;
    CalibrationFile file;
    bool versionSeen = false;
    std::istringstream in(text);
    int number = 0;
    for (std::string line; std::getline(in, line);) {
        ++number;
        const auto words = calibrationWordsOf(line);
        if (words.empty())
            continue;
        std::optional<std::string> problem;
        if (!versionSeen) {
            problem = versionProblem(words);
            versionSeen = true;
            if (problem && words[0] != "ronny_calibration") {
                result.problems.push_back({number, *problem});
                return result; // not a calibration file at all: its lines mean nothing
            }
        } else if (words[0] == "robot") {
            if (words.size() != 2)
                problem = "robot takes one word: robot NAME";
            else if (!file.robot.empty())
                problem = "robot is given twice";
            else
                file.robot = words[1];
        } else {
            problem = readFieldLine(words, file);
        }
        if (problem)
            result.problems.push_back({number, *problem});
    }
    if (!versionSeen)
        result.problems.push_back({0, "the file is empty: a calibration file starts with \"ronny_calibration " +
                                          std::to_string(kCalibrationFileVersion) + "\""});
    if (result.problems.empty())
        result.file = file;
    return result;
}

CalibrationReadResult readCalibrationFile(const std::string &path)
{
    std::string why;
    const auto text = ronny::sim::readBoundedTextFile(path, kMaxCalibrationFileBytes, "calibration file", &why);
    if (!text) {
        CalibrationReadResult result;
        result.problems.push_back({0, why});
        return result;
    }
    return parseCalibration(*text);
}

std::string formatCalibration(const CalibrationFile &file)
{
    std::ostringstream out;
    out << "; Ronny calibration: written to a robot with `ronny calibration --write` or the\n"
           "; station's Bring-up (docs/bring-up.md).\n";
    out << "ronny_calibration " << kCalibrationFileVersion << "\n";
    if (!file.robot.empty())
        out << "robot " << file.robot << "\n";
    for (CalUnit unit : kCalUnits)
        for (int field = 1; field <= fieldCount(unit); ++field)
            if (const auto value = file.values.value(unit, field))
                out << calUnitName(unit) << "." << fieldName(unit, field) << " " << *value << "\n";
    return out.str();
}

bool writeCalibrationFile(const std::string &path, const CalibrationFile &file, std::string *why)
{
    const std::string partial = path + ".partial";
    {
        std::ofstream out(partial, std::ios::binary | std::ios::trunc);
        out << formatCalibration(file);
        out.flush();
        if (!out) {
            *why = "cannot write " + partial + ": " + std::strerror(errno);
            std::remove(partial.c_str());
            return false;
        }
    }
    if (std::rename(partial.c_str(), path.c_str()) != 0) {
        *why = "cannot rename " + partial + " to " + path + ": " + std::strerror(errno);
        std::remove(partial.c_str());
        return false;
    }
    return true;
}

} // namespace ronny::bringup
