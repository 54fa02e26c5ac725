// libFuzzer target for `ronny export --csv`: any bytes are read as a
// recording file, its records decoded (both dialects) and turned into CSV
// rows as the command does. Every event makes at most one row; a row is one
// line of seven cells (time as seconds with six decimals and equal to the
// event's time, five distances that are empty or 0..65535, the driven
// distance as a whole number), short, and only received messages make rows.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "cli/csv_rows.hpp"
#include "recording/reader.hpp"
#include "recording/timed_decoder.hpp"

using namespace ronny::recording;

namespace {

void check(bool condition)
{
    if (!condition)
        std::abort();
}

bool allDigits(const std::string &text) { return text.find_first_not_of("0123456789") == std::string::npos; }

std::vector<std::string> cellsOf(const std::string &row)
{
    std::vector<std::string> cells(1);
    for (char c : row) {
        if (c == ',')
            cells.emplace_back();
        else
            cells.back() += c;
    }
    return cells;
}

void checkRow(const std::string &row, const TimedEvent &timed)
{
    check(timed.direction == Direction::Received && !timed.event.isError);
    check(row.size() <= 96 && row.back() == '\n' && row.find('\n') == row.size() - 1);
    const std::vector<std::string> cells = cellsOf(row.substr(0, row.size() - 1));
    check(cells.size() == 1 + RONNY_IR_COUNT + 1);
    const std::string &time = cells.front();
    const std::size_t point = time.find('.');
    check(point != std::string::npos && point > 0 && time.size() == point + 7);
    check(allDigits(time.substr(0, point)) && allDigits(time.substr(point + 1)));
    check(std::stoull(time.substr(0, point)) * 1000000 + std::stoull(time.substr(point + 1)) == timed.timeUs);
    for (unsigned sensor = 0; sensor < RONNY_IR_COUNT; ++sensor) {
        const std::string &mm = cells[1 + sensor];
        check(mm.size() <= 5 && allDigits(mm) && (mm.empty() || std::stoul(mm) <= 65535));
    }
    const std::string &driven = cells.back();
    check(!driven.empty() && allDigits(driven[0] == '-' ? driven.substr(1) : driven));
}

void exportRows(const Recording &recording, ronny_dialect dialect)
{
    TimedDecoder decoder(dialect);
    ronny::cli::CsvRows rows;
    std::vector<TimedEvent> events;
    std::size_t made = 0;
    const auto writeRows = [&] {
        for (const TimedEvent &timed : events) {
            std::string row;
            rows.add(timed, row);
            if (!row.empty()) {
                checkRow(row, timed);
                ++made;
            }
        }
        events.clear();
    };
    for (const Record &record : recording.records) {
        decoder.feed(record, events);
        writeRows();
    }
    decoder.finish(events);
    writeRows();
    check(rows.rows() == made);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, std::size_t size)
{
    const Recording recording = parseRecording(data, size);
    exportRows(recording, RONNY_DIALECT_STANDARD);
    exportRows(recording, RONNY_DIALECT_2015);
    return 0;
}
