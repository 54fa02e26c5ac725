#include "mission/phase_inference.hpp"

#include <algorithm>
#include <cstdlib>

namespace ronny::mission {

namespace {
template <ronny_msg_id Id> Square squareOf(const ronny::Message &message)
{
    const auto &fields = ronny::as<Id>(message);
    return Square{fields.x, fields.y};
}
} // namespace

void PhaseInference::clear() { *this = PhaseInference(); }

void PhaseInference::change(uint64_t timeUs, Phase phase, std::vector<PhaseChange> &out)
{
    if (phase == phase_)
        return;
    phase_ = phase;
    out.push_back({timeUs, phase, position_});
}

void PhaseInference::apply(uint64_t timeUs, const ronny::Message &message, std::vector<PhaseChange> &out)
{
    switch (ronny::idOf(message)) {
    case RONNY_MSG_MANUAL_MODE:
        if (isRunning(phase_))
            change(timeUs, Phase::ABORTED_MANUAL_SWITCH, out);
        armedUs_.reset();
        change(timeUs, Phase::MANUAL, out);
        break;
    case RONNY_MSG_AUTONOMOUS_MODE:
        // Once at the start button (2015), or at power-on and at the start
        // button (this firmware): the latest is the start. During a mission
        // it means the robot started afresh.
        armedUs_ = timeUs;
        change(timeUs, Phase::IDLE, out);
        break;
    case RONNY_MSG_ODOMETRY:
        onOdometry(timeUs, ronny::as<RONNY_MSG_ODOMETRY>(message).distance_mm, Odometer::kLongestRelayUs, out);
        break;
    case RONNY_MSG_ODOMETRY_2015:
        onOdometry(timeUs, ronny::as<RONNY_MSG_ODOMETRY_2015>(message).distance_mm, Odometer::kLongestRelay2015Us,
                   out);
        break;
    case RONNY_MSG_POSITION:
        onMotion(timeUs, out);
        onPosition(timeUs, squareOf<RONNY_MSG_POSITION>(message), out);
        break;
    case RONNY_MSG_MAPPED_SQUARE:
        onMapSquare(timeUs, squareOf<RONNY_MSG_MAPPED_SQUARE>(message), Cell::Drivable, out);
        break;
    case RONNY_MSG_MAPPED_WALL:
        onMapSquare(timeUs, squareOf<RONNY_MSG_MAPPED_WALL>(message), Cell::Wall, out);
        break;
    case RONNY_MSG_MAPPED_GOAL: {
        const Square goal = squareOf<RONNY_MSG_MAPPED_GOAL>(message);
        if (phase_ == Phase::SEARCH) {
            goal_ = goal;
            change(timeUs, Phase::RETURN, out);
        } else if (!goal_ && isRunning(phase_)) {
            goal_ = goal;
        }
        break;
    }
    default:
        break;
    }
}

void PhaseInference::onMotion(uint64_t timeUs, std::vector<PhaseChange> &out)
{
    if (phase_ != Phase::IDLE || !armedUs_)
        return;
    // A fresh mission: the robot starts with a fresh map.
    const uint64_t began = timeUs - *armedUs_ <= kArmedWindowUs ? *armedUs_ : timeUs;
    armedUs_.reset();
    goal_.reset();
    position_ = kStartArea;
    map_ = {};
    resendRun_ = 0;
    change(began, Phase::ENTER_MAZE, out);
}

void PhaseInference::onOdometry(uint64_t timeUs, int distanceMm, uint64_t longestRelayUs,
                                std::vector<PhaseChange> &out)
{
    odometer_.add(timeUs, std::abs(distanceMm), longestRelayUs);
    odometrySeen_ = true;
    drivenSinceGrabMm_ += std::abs(distanceMm);
    if (distanceMm != 0)
        onMotion(timeUs, out);
}

void PhaseInference::onPosition(uint64_t timeUs, Square square, std::vector<PhaseChange> &out)
{
    position_ = square;
    resendRun_ = 0;
    switch (phase_) {
    case Phase::ENTER_MAZE:
        change(timeUs, Phase::SEARCH, out);
        break;
    case Phase::RETURN:
        if (square == kStartSquare) {
            drivenSinceGrabMm_ = 0;
            grabBeganUs_ = timeUs;
            change(timeUs, Phase::GRAB_PACKAGE, out);
        }
        break;
    case Phase::GRAB_PACKAGE:
        // Back in from the start area: this firmware reports the start
        // square, the 2015 robot the square after it; either way the
        // navigation began with the drive to that square.
        if (!odometrySeen_ || drivenSinceGrabMm_ >= kGrabExcursionMm)
            change(squareDriveBegan(timeUs, grabBeganUs_), Phase::NAVIGATE_TO_GOAL, out);
        break;
    case Phase::NAVIGATE_TO_GOAL:
        if (goal_ && square == *goal_)
            change(timeUs, Phase::DROP_PACKAGE, out);
        break;
    case Phase::DROP_PACKAGE:
        change(timeUs, Phase::END, out);
        break;
    default:
        break;
    }
    if (isRunning(phase_) && phase_ != Phase::ENTER_MAZE && square == kStartArea)
        change(timeUs, Phase::DONE, out);
}

uint64_t PhaseInference::squareDriveBegan(uint64_t timeUs, uint64_t notBeforeUs) const
{
    // The position came with the odometry of the same moment at the latest.
    const std::optional<double> here = odometer_.distanceAt(timeUs);
    const double at = here.value_or(odometer_.totalMm());
    // The drive began after the last pause (the turn back in), and not
    // more than a square before (a pause the 100 mm steps of the 2015 robot
    // hide).
    uint64_t began = notBeforeUs;
    if (const std::optional<uint64_t> square = odometer_.lastTimeAtMost(at - kSquareMm, timeUs))
        began = std::max(began, *square);
    if (const std::optional<uint64_t> pause = odometer_.driveBegan(timeUs))
        began = std::max(began, *pause);
    return std::min(began, timeUs);
}

void PhaseInference::onMapSquare(uint64_t timeUs, Square square, Cell cell, std::vector<PhaseChange> &out)
{
    Cell &known = map_[static_cast<std::size_t>(square.x)][static_cast<std::size_t>(square.y)];
    const bool again = known == cell;
    known = cell;
    if (phase_ == Phase::ENTER_MAZE && cell == Cell::Drivable)
        change(timeUs, Phase::SEARCH, out);
    if (square == position_)
        return; // the square the robot stands on, sent with its position
    if (!again || !isRunning(phase_) || phase_ == Phase::ENTER_MAZE) {
        resendRun_ = 0;
        return;
    }
    if (resendRun_++ == 0)
        resendBeganUs_ = timeUs;
    if (resendRun_ >= kResendRun)
        change(resendBeganUs_, Phase::DONE, out);
}

} // namespace ronny::mission
