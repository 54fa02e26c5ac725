#include "tests/support/pose_truth.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "pose/pose_estimator.hpp"
#include "protocol/ronny_message.hpp"

namespace ronny::pose::test {

namespace {

// A message of the stream with the byte count at which it was complete and
// the time its chunk arrived.
struct Arrival {
    uint64_t completeAt;
    double timeS;
    ronny::Message message;
};

// An event's time is that of the chunk holding its header byte, as a
// recording's (recording/timed_decoder.hpp).
std::vector<Arrival> decodeChunks(const std::vector<Chunk> &chunks, ronny_dialect dialect)
{
    ronny::Decoder decoder(dialect);
    std::vector<Arrival> arrivals;
    std::vector<ronny::Event> events;
    std::vector<std::pair<uint64_t, double>> chunkStarts; // stream offset -> time
    uint64_t offset = 0;
    for (const Chunk &chunk : chunks) {
        chunkStarts.emplace_back(offset, chunk.timeS);
        offset += chunk.bytes.size();
        events.clear();
        decoder.feed(chunk.bytes.data(), chunk.bytes.size(), events);
        for (ronny::Event &event : events) {
            if (event.isError)
                continue;
            const auto holder = std::upper_bound(chunkStarts.begin(), chunkStarts.end(),
                                                 std::pair<uint64_t, double>(event.offset, 1e300)) - 1;
            arrivals.push_back({event.offset + event.frame.size(), holder->second, std::move(event.message)});
        }
    }
    return arrivals;
}

// Sums the errors of the samples compared.
class ErrorSum {
public:
    void add(const Pose *estimate, const TruthSample &truth, const sim::MapPose &start)
    {
        if (!estimate) {
            const bool moved = std::hypot(truth.pose.xMm - start.xMm, truth.pose.yMm - start.yMm) > 20.0;
            errors_.unknownWhileMoved += moved ? 1 : 0;
            return;
        }
        const double position = std::hypot(estimate->xMm - truth.pose.xMm, estimate->yMm - truth.pose.yMm);
        // An unknown heading is as far off as a heading can be.
        const double heading =
            estimate->headingDeg ? std::abs(degreesBetween(*estimate->headingDeg, truth.pose.headingDeg)) : 180.0;
        ++errors_.samples;
        positionSquares_ += position * position;
        headingSquares_ += heading * heading;
        if (position > errors_.maxPositionMm) {
            errors_.maxPositionMm = position;
            errors_.worstPositionAtS = truth.simS;
        }
        if (heading > errors_.maxHeadingDeg) {
            errors_.maxHeadingDeg = heading;
            errors_.worstHeadingAtS = truth.simS;
        }
    }
    TrackErrors result() const
    {
        TrackErrors errors = errors_;
        if (errors.samples > 0) {
            errors.rmsPositionMm = std::sqrt(positionSquares_ / errors.samples);
            errors.rmsHeadingDeg = std::sqrt(headingSquares_ / errors.samples);
        }
        return errors;
    }

private:
    TrackErrors errors_;
    double positionSquares_ = 0.0;
    double headingSquares_ = 0.0;
};

std::vector<std::string> splitCsvLine(const std::string &line)
{
    std::vector<std::string> fields;
    std::string field;
    std::istringstream in(line);
    while (std::getline(in, field, ','))
        fields.push_back(field);
    if (!line.empty() && line.back() == ',')
        fields.emplace_back();
    return fields;
}

double number(const std::string &text, const std::string &line)
{
    try {
        std::size_t used = 0;
        const double value = std::stod(text, &used);
        if (used == text.size())
            return value;
    } catch (const std::exception &) {
    }
    throw std::runtime_error("not a number in line \"" + line + "\"");
}

PoseSource sourceNamed(const std::string &name, const std::string &line)
{
    for (PoseSource source : {PoseSource::Position, PoseSource::Odometry, PoseSource::StartArea, PoseSource::Unknown}) {
        if (name == poseSourceName(source))
            return source;
    }
    throw std::runtime_error("unknown source in line \"" + line + "\"");
}

// Calls `row` for every line after the header, split at commas.
template <typename Row> void forEachCsvRow(const std::string &csv, const std::string &header, Row row)
{
    std::istringstream in(csv);
    std::string line;
    if (!std::getline(in, line) || line != header)
        throw std::runtime_error("the header is not \"" + header + "\": \"" + line + "\"");
    while (std::getline(in, line)) {
        if (!line.empty())
            row(splitCsvLine(line), line);
    }
}

} // namespace

std::string TrackErrors::describe() const
{
    char text[256];
    std::snprintf(text, sizeof text,
                  "position max %.1f mm (at %.2f s), rms %.1f mm; heading max %.1f deg (at %.2f s), rms %.1f deg; "
                  "%d samples",
                  maxPositionMm, worstPositionAtS, rmsPositionMm, maxHeadingDeg, worstHeadingAtS, rmsHeadingDeg,
                  samples);
    return text;
}

TrackErrors measureEstimate(const std::vector<Chunk> &chunks, const std::vector<TruthSample> &truth,
                            ronny_dialect dialect, bool speedChecked)
{
    const std::vector<Arrival> arrivals = decodeChunks(chunks, dialect);
    PoseEstimator estimator;
    estimator.setSpeedChecked(speedChecked);
    ErrorSum sum;
    std::size_t next = 0;
    for (const TruthSample &sample : truth) {
        while (next < arrivals.size() && arrivals[next].completeAt <= sample.pcBytes) {
            estimator.apply(arrivals[next].message, arrivals[next].timeS);
            if (std::getenv("TRUTH_DEBUG") && ronny::idOf(arrivals[next].message) == RONNY_MSG_POSITION && estimator.pose())
                std::fprintf(stderr, "%.2f position -> (%.0f, %.0f) truth (%.0f, %.0f) h %.0f est h %.0f\n", sample.simS,
                             estimator.pose()->xMm, estimator.pose()->yMm, sample.pose.xMm, sample.pose.yMm,
                             sample.pose.headingDeg, estimator.pose()->headingDeg.value_or(-1));
            ++next;
        }
        sum.add(estimator.pose() ? &*estimator.pose() : nullptr, sample, truth.front().pose);
        if (std::getenv("TRUTH_SERIES") && estimator.pose() && static_cast<int>(sample.simS * 100) % 50 == 0)
            std::fprintf(stderr, "%.2f est (%.0f, %.0f, %.1f) truth (%.0f, %.0f, %.1f)\n", sample.simS, estimator.pose()->xMm,
                         estimator.pose()->yMm, estimator.pose()->headingDeg.value_or(-1), sample.pose.xMm, sample.pose.yMm,
                         sample.pose.headingDeg);
    }
    return sum.result();
}

std::vector<TrackRow> expectedTrack(const std::vector<Chunk> &chunks, ronny_dialect dialect, bool speedChecked)
{
    PoseEstimator estimator;
    estimator.setSpeedChecked(speedChecked);
    std::vector<TrackRow> rows;
    for (const Arrival &arrival : decodeChunks(chunks, dialect)) {
        // The recording keeps microseconds, as the rows' times do.
        const double timeS = std::floor(arrival.timeS * 1e6) / 1e6;
        if (estimator.apply(arrival.message, timeS).poseChanged && estimator.pose())
            rows.push_back({timeS, *estimator.pose()});
    }
    return rows;
}

std::vector<TrackRow> parseTrackCsv(const std::string &csv)
{
    std::vector<TrackRow> rows;
    forEachCsvRow(csv, "time_s,x_mm,y_mm,heading_deg,source", [&](const std::vector<std::string> &fields,
                                                                   const std::string &line) {
        if (fields.size() != 5)
            throw std::runtime_error("not five fields: \"" + line + "\"");
        TrackRow row;
        row.timeS = number(fields[0], line);
        row.pose.xMm = number(fields[1], line);
        row.pose.yMm = number(fields[2], line);
        if (!fields[3].empty())
            row.pose.headingDeg = number(fields[3], line);
        row.pose.positionSource = sourceNamed(fields[4], line);
        rows.push_back(row);
    });
    return rows;
}

TrackErrors measureTrack(const std::vector<TrackRow> &track, const std::vector<Chunk> &chunks,
                         const std::vector<TruthSample> &truth)
{
    ErrorSum sum;
    std::size_t chunk = 0;
    uint64_t bytesBefore = 0; // in the chunks before `chunk`
    std::size_t row = 0;
    for (const TruthSample &sample : truth) {
        // The chunk that brought the sample's last byte.
        while (chunk < chunks.size() && bytesBefore + chunks[chunk].bytes.size() < sample.pcBytes) {
            bytesBefore += chunks[chunk].bytes.size();
            ++chunk;
        }
        const double known = sample.pcBytes == 0 || chunk == chunks.size() ? (sample.pcBytes == 0 ? -1.0 : 1e300)
                                                                            : chunks[chunk].timeS;
        while (row < track.size() && track[row].timeS <= known)
            ++row;
        sum.add(row > 0 ? &track[row - 1].pose : nullptr, sample, truth.front().pose);
    }
    return sum.result();
}

std::vector<TruthSample> parseTruthCsv(const std::string &csv)
{
    std::vector<TruthSample> samples;
    forEachCsvRow(csv, "sim_s,pc_bytes,x_mm,y_mm,heading_deg,collisions",
                  [&](const std::vector<std::string> &fields, const std::string &line) {
                      if (fields.size() != 6)
                          throw std::runtime_error("not six fields: \"" + line + "\"");
                      TruthSample sample;
                      sample.simS = number(fields[0], line);
                      sample.pcBytes = static_cast<uint64_t>(number(fields[1], line));
                      sample.pose = {number(fields[2], line), number(fields[3], line), number(fields[4], line)};
                      sample.collisions = static_cast<int>(number(fields[5], line));
                      samples.push_back(sample);
                  });
    return samples;
}

} // namespace ronny::pose::test
