#include "runscore/run_scorer.hpp"

#include <algorithm>

namespace ronny::runscore {

void RunScorer::apply(const std::vector<recording::TimedEvent> &events)
{
    for (const recording::TimedEvent &event : events) {
        apply(event);
    }
}

void RunScorer::apply(const recording::TimedEvent &timed)
{
    if (timed.event.isError || timed.direction != recording::Direction::Received) {
        return; // what the station sent is in force once the robot reports it
    }
    const ronny::Message &message = timed.event.message;
    switch (ronny::idOf(message)) {
    case RONNY_MSG_SENSOR_RELAY:
        onReading(timed.timeUs, as<RONNY_MSG_SENSOR_RELAY>(message).mm);
        break;
    case RONNY_MSG_SENSOR_READINGS: // the 2015 communication unit relays 0x40 itself
        onReading(timed.timeUs, as<RONNY_MSG_SENSOR_READINGS>(message).mm);
        break;
    case RONNY_MSG_ODOMETRY: {
        const auto &odometry = as<RONNY_MSG_ODOMETRY>(message);
        onOdometry(timed.timeUs, odometry.distance_mm, odometry.rotation_deg);
        break;
    }
    case RONNY_MSG_ODOMETRY_2015: // distance only: straights end where the robot stands
        onOdometry(timed.timeUs, as<RONNY_MSG_ODOMETRY_2015>(message).distance_mm, 0);
        break;
    case RONNY_MSG_AUTONOMOUS_MODE:
        onManual(false);
        break;
    case RONNY_MSG_MANUAL_MODE:
        onManual(true);
        break;
    case RONNY_MSG_REGULATOR_SETTINGS: {
        const auto &report = as<RONNY_MSG_REGULATOR_SETTINGS>(message);
        gains_ = RegulatorGains{report.kp * RONNY_GAIN_UNIT, report.kd * RONNY_GAIN_UNIT, report.trim};
        break;
    }
    default:
        break;
    }
}

void RunScorer::onReading(uint64_t timeUs, const std::array<uint16_t, RONNY_IR_COUNT> &mm)
{
    latest_ = wallError_.sample(timeUs, mm);
    end(finder_.tick(timeUs));
    if (finder_.driving() && latest_->regulated()) {
        tail_.push_back(latest_->errorMm);
        tailTimes_.push_back(timeUs);
    }
}

void RunScorer::onOdometry(uint64_t timeUs, int distanceMm, int rotationDeg)
{
    if (manual_) {
        return;
    }
    const bool wasDriving = finder_.driving();
    const std::optional<Stretch> ended = finder_.odometry(timeUs, distanceMm, rotationDeg);
    if (ended || !wasDriving) {
        end(ended);
    }
    if (finder_.driving()) {
        if (!wasDriving || ended) {
            openGains_ = gains_;
        }
        keepSamplesUpTo(timeUs);
    }
}

void RunScorer::onManual(bool manual)
{
    if (manual && !manual_) {
        end(finder_.finish());
    }
    manual_ = manual;
}

void RunScorer::finish() { end(finder_.finish()); }

// The open stretch reaches timeUs: its samples up to then are its own.
void RunScorer::keepSamplesUpTo(uint64_t timeUs)
{
    std::size_t kept = 0;
    while (kept < tail_.size() && tailTimes_[kept] <= timeUs) {
        open_.add(tail_[kept]);
        ++kept;
    }
    tail_.erase(tail_.begin(), tail_.begin() + static_cast<std::ptrdiff_t>(kept));
    tailTimes_.erase(tailTimes_.begin(), tailTimes_.begin() + static_cast<std::ptrdiff_t>(kept));
}

void RunScorer::dropOpenStretch()
{
    open_ = ErrorStatistics();
    tail_.clear();
    tailTimes_.clear();
}

// A stretch ended (or none did, and the samples gathered belong to none).
void RunScorer::end(const std::optional<Stretch> &stretch)
{
    if (!stretch) {
        if (!finder_.driving()) {
            dropOpenStretch();
        }
        return;
    }
    keepSamplesUpTo(stretch->endUs);
    StraightScore score;
    score.number = ++straightCount_;
    score.stretch = *stretch;
    score.error = open_;
    score.error.endStretch(stretch->lengthMm);
    score.gains = openGains_;
    dropOpenStretch();
    total_.merge(score.error);
    if (score.gains) {
        auto same = std::find_if(byGains_.begin(), byGains_.end(),
                                 [&score](const auto &entry) { return entry.first == *score.gains; });
        if (same == byGains_.end()) {
            byGains_.emplace_back(*score.gains, ErrorStatistics());
            same = byGains_.end() - 1;
        }
        same->second.merge(score.error);
    }
    straights_.push_back(std::move(score));
    if (straights_.size() > kMaxStraights) {
        straights_.pop_front();
    }
}

void RunScorer::clear() { *this = RunScorer(); }

} // namespace ronny::runscore
