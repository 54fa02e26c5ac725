// The rows of `ronny export --csv`: one row per sensor message the robot
// sent (0xB0, and 0x40 when the robot relays that): time, the five IR
// distances, and the distance driven so far (the sum of the odometry
// messages' distance_mm up to that row). Fed decoded events as they come,
// so a recording of any length is exported in constant memory.
#ifndef RONNY_CLI_CSV_ROWS_HPP
#define RONNY_CLI_CSV_ROWS_HPP

#include <cstddef>
#include <cstdint>
#include <string>

#include "recording/timed_event.hpp"

namespace ronny::cli {

// A session time as the CSV exports write it: seconds with six decimals.
std::string csvTime(uint64_t timeUs);

class CsvRows {
public:
    // The first line: the columns' names.
    static std::string header();
    // Appends to `text` the row that `timed` makes, if it makes one.
    void add(const recording::TimedEvent &timed, std::string &text);
    std::size_t rows() const { return rows_; }

private:
    long long drivenMm_ = 0;
    std::size_t rows_ = 0;
};

} // namespace ronny::cli

#endif
