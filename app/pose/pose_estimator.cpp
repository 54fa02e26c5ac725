#include "pose/pose_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "pose/map_area.hpp"
#include "sim/robot_geometry.hpp"

namespace ronny::pose {

namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
// A robot turning in place moves both wheels, and the sensor unit sends a
// message when either has made ODOMETRY_TICKS_PER_MESSAGE ticks: the turn of
// one message (6.4 degrees), which is at most what waits in the sensor unit.
constexpr double kTurnPerMessageDeg =
    2.0 * ODOMETRY_TICKS_PER_MESSAGE * ODOMETRY_ROTATION_PER_TICK_256 / 256.0;
constexpr double kLeastTurnDeg = 2.0;
constexpr double kUnsentTurnShare = 1.0 / 3.0;

// The compass heading of a move between two squares (counter-clockwise from
// north); the larger component wins when the robot seems to have jumped
// diagonally (a lost position message). Nothing when it did not move.
std::optional<double> compassOfMove(MapSquare from, MapSquare to)
{
    const int rows = to.x - from.x;
    const int columns = to.y - from.y;
    if (rows == 0 && columns == 0) {
        return std::nullopt;
    }
    if (std::abs(rows) >= std::abs(columns)) {
        return rows < 0 ? 0.0 : 180.0;
    }
    return columns > 0 ? 270.0 : 90.0;
}

// The compass direction (0, 90, 180, 270) a heading is close to, if any.
std::optional<double> nearestCompass(const std::optional<double> &heading)
{
    if (!heading) {
        return std::nullopt;
    }
    const double compass = normalisedDegrees(std::round(*heading / 90.0) * 90.0);
    if (std::abs(degreesBetween(compass, *heading)) > PoseEstimator::kAnchorHeadingWithinDeg) {
        return std::nullopt;
    }
    return compass;
}

std::string squareText(int x, int y) { return "(" + std::to_string(x) + ", " + std::to_string(y) + ")"; }

std::string numberText(double value) { return std::to_string(std::lround(value)); }

// "0.3": seconds to a tenth.
std::string tenthsText(double seconds)
{
    const long tenths = std::lround(seconds * 10);
    return std::to_string(tenths / 10) + "." + std::to_string(std::labs(tenths % 10));
}

// A move of `distanceMm` along an arc that turns by `rotationRad` is a chord
// of that length times sinc(rotation / 2), in the direction halfway through
// the turn: exact for an arc of constant curvature, which is how the robot
// drives between two odometry messages.
double chordOf(double distanceMm, double rotationRad)
{
    const double half = rotationRad / 2.0;
    return std::abs(half) < 1e-9 ? distanceMm : distanceMm * std::sin(half) / half;
}

} // namespace

PoseEstimator::Verdict PoseEstimator::apply(const ronny::Message &message, double timeS)
{
    switch (ronny::idOf(message)) {
    case RONNY_MSG_POSITION: {
        const auto &position = as<RONNY_MSG_POSITION>(message);
        return applyPosition(position.x, position.y, timeS);
    }
    case RONNY_MSG_ODOMETRY: {
        const auto &odometry = as<RONNY_MSG_ODOMETRY>(message);
        return applyOdometry(odometry.distance_mm, odometry.rotation_deg, timeS);
    }
    case RONNY_MSG_ODOMETRY_2015:
        return applyDistanceOnly(as<RONNY_MSG_ODOMETRY_2015>(message).distance_mm, timeS);
    case RONNY_MSG_AUTONOMOUS_MODE:
        return applyMode(Mode::Autonomous, timeS);
    case RONNY_MSG_MANUAL_MODE:
        return applyMode(Mode::Manual, timeS);
    case RONNY_MSG_REGULATOR_SETTINGS:
        return applyRegulatorReport(timeS);
    default:
        return {};
    }
}

void PoseEstimator::startSession()
{
    mode_ = Mode::Unknown;
    pose_.reset();
    unsentTurnDeg_ = 0.0;
    switchedAtS_.reset();
    lastPosition_.reset();
    rotationReported_ = false;
    budget_.reset();
    counters_ = Counters{};
    ++segment_;
}

void PoseEstimator::setPose(const Pose &pose)
{
    if (pose_ && std::hypot(pose.xMm - pose_->xMm, pose.yMm - pose_->yMm) > kPathBreakMm) {
        ++segment_;
    }
    pose_ = pose;
}

Pose PoseEstimator::base(double timeS) const
{
    if (pose_) {
        return *pose_;
    }
    return Pose{centreMm(kStartArea.x), centreMm(kStartArea.y), 0.0, PoseSource::StartArea, PoseSource::StartArea,
                timeS};
}

void PoseEstimator::restartInStartArea(double timeS)
{
    switchedAtS_.reset();
    pose_.reset();
    pose_ = base(timeS);
    unsentTurnDeg_ = 0.0;
    lastPosition_.reset();
    budget_.reset();
    ++counters_.restarts;
    ++segment_;
}

PoseEstimator::Verdict PoseEstimator::applyMode(Mode mode, double timeS)
{
    const bool restart = mode_ == Mode::Unknown || mode_ == mode;
    mode_ = mode;
    if (restart) {
        restartInStartArea(timeS);
        return {true, {}};
    }
    // The switch flipped (the robot is where it was, doing something else),
    // unless the control unit's regulator report follows: then it started
    // afresh with its switch the other way (applyRegulatorReport).
    switchedAtS_ = timeS;
    ++segment_;
    return {false, {}};
}

PoseEstimator::Verdict PoseEstimator::applyRegulatorReport(double timeS)
{
    // The control unit reports its regulator after the mode at power-on and
    // when a mission starts, never after a flip of the switch alone (nor in
    // answer to the station's request, which no mode report precedes).
    const bool restarted = switchedAtS_ && timeS - *switchedAtS_ <= kRestartReportWithinS;
    switchedAtS_.reset();
    if (!restarted) {
        return {};
    }
    restartInStartArea(timeS);
    return {true, {}};
}

std::optional<double> PoseEstimator::headingAtPosition(const std::optional<double> &compass,
                                                       const std::optional<double> &current) const
{
    // Without odometry's rotation nothing but the moves turns the heading.
    if (compass && (!current || !rotationReported_)) {
        return compass;
    }
    // With it, a move close to it draws it a part of the way towards the
    // move's direction (the robot drives the corridor's middle, held
    // parallel to its walls): so the odometry's error cannot grow without
    // end, while a report at the start of an arc, already turning, moves it
    // little. A move far from it is a turn under way.
    if (compass && std::abs(degreesBetween(*current, *compass)) <= kAnchorHeadingWithinDeg) {
        return normalisedDegrees(*current + kAnchorShare * degreesBetween(*current, *compass));
    }
    return current;
}

PoseEstimator::Verdict PoseEstimator::applyPosition(int x, int y, double timeS)
{
    Verdict verdict;
    const MapSquare square{x, y};
    int squares = 0;
    if (!onMap(square)) {
        verdict.suspect = "position " + squareText(x, y) + " is outside the 33 x 33 map";
    } else if (!inMazeArea(square)) {
        verdict.suspect = "position " + squareText(x, y) + " is outside any maze (more than " +
                          std::to_string(kMazeReach) + " squares from the start square)";
    } else if (speedChecked_ && !positionReachable(lastPosition_, lastPositionS_, square, timeS, squares)) {
        verdict.suspect = std::to_string(squares) + " squares from the last position in " +
                          tenthsText(timeS - lastPositionS_) + " s";
    }
    if (!verdict.suspect.empty()) {
        ++counters_.suspectPositions;
        return verdict;
    }
    const std::optional<double> compass = lastPosition_ ? compassOfMove(*lastPosition_, square) : std::nullopt;
    // The robot enters the maze at the start square facing north: the first
    // report of a mission.
    const bool entering = square == kStartSquare && !lastPosition_ && (!pose_ || !pose_->headingDeg);
    const std::optional<double> current =
        pose_ && pose_->headingDeg ? pose_->headingDeg : entering ? std::optional<double>(0.0) : std::nullopt;
    const std::optional<double> heading = headingAtPosition(compass, current);
    // Kept as it was, drawn towards the move (still the odometry's), or the
    // move's (or the entrance's) own.
    const bool hadHeading = pose_ && pose_->headingDeg;
    PoseSource headingSource = PoseSource::Unknown;
    if (heading && hadHeading) {
        headingSource = heading == current ? pose_->headingSource
                        : rotationReported_ ? PoseSource::Odometry
                                            : PoseSource::Position;
    } else if (heading) {
        headingSource = PoseSource::Position;
    }
    const auto [xMm, yMm] = placeInSquare(square, compass ? compass : nearestCompass(heading));
    if (heading != current) {
        unsentTurnDeg_ = 0.0; // the heading is the move's now
    }
    setPose(Pose{xMm, yMm, heading, PoseSource::Position, headingSource, timeS});
    lastPosition_ = square;
    lastPositionS_ = timeS;
    verdict.poseChanged = true;
    return verdict;
}

std::pair<double, double> PoseEstimator::placeInSquare(MapSquare square, const std::optional<double> &travel) const
{
    const double centreX = centreMm(square.x);
    const double centreY = centreMm(square.y);
    // Only odometry with rotation (the standard dialect's) says how far into
    // the square the robot has come; the 2015 robot's comes in 100 mm
    // pieces and its control unit reports squares at their centres.
    if (!travel || !rotationReported_ || !pose_ || pose_->positionSource != PoseSource::Odometry) {
        return {centreX, centreY};
    }
    // Along the way the robot came, the odometry says how far into the
    // square it is (a report comes at the centre, or as the robot enters the
    // square to take a corner on an arc), within the square; across it, the
    // robot is on the middle line, where the wall regulator holds it.
    const double reach = kSquareMm / 2 - 1.0;
    const bool alongX = *travel == 0.0 || *travel == 180.0;
    if (alongX) {
        return {std::clamp(pose_->xMm, centreX - reach, centreX + reach), centreY};
    }
    return {centreX, std::clamp(pose_->yMm, centreY - reach, centreY + reach)};
}

bool PoseEstimator::refuseOdometry(double distanceMm, double rotationDeg, double timeS, Verdict &verdict)
{
    if (speedChecked_ && !budget_.spend(distanceMm, rotationDeg, timeS)) {
        verdict.suspect = "odometry " + numberText(distanceMm) + " mm, " + numberText(rotationDeg) +
                          " degrees: faster than the robot drives";
    }
    if (!verdict.suspect.empty()) {
        ++counters_.suspectOdometry;
        return true;
    }
    return false;
}

PoseEstimator::Verdict PoseEstimator::applyOdometry(double distanceMm, double rotationDeg, double timeS)
{
    Verdict verdict;
    if (refuseOdometry(distanceMm, rotationDeg, timeS, verdict)) {
        return verdict;
    }
    if (distanceMm == 0 && rotationDeg == 0 && pose_) {
        return verdict;
    }
    Pose next = base(timeS);
    next.timeS = timeS;
    double unsentTurnAfter = unsentTurnDeg_;
    if (next.headingDeg) {
        const double startRad = (*next.headingDeg - unsentTurnDeg_) * kDegToRad;
        const double turnRad = rotationDeg * kDegToRad;
        const double chord = chordOf(distanceMm, turnRad);
        const double directionRad = startRad + turnRad / 2.0;
        // Heading 0 faces north (decreasing x); 90 faces west (decreasing
        // y): counter-clockwise seen from above.
        next.xMm -= chord * std::cos(directionRad);
        next.yMm -= chord * std::sin(directionRad);
        // Up to a message's worth of the same turn waits in the sensor unit
        // (half of it on average while the turn goes on); a degree or so is
        // the whole-degree rounding of a straight drive, not a turn. A third
        // is the guess with the least worst error when the robot may also
        // brake against the turn (a reverse pulse the waiting ticks undo).
        const double unsentTurn =
            std::abs(rotationDeg) < kLeastTurnDeg
                ? 0.0
                : std::copysign(std::min(std::abs(rotationDeg), kTurnPerMessageDeg) * kUnsentTurnShare, rotationDeg);
        next.headingDeg = normalisedDegrees(*next.headingDeg - unsentTurnDeg_ + rotationDeg + unsentTurn);
        unsentTurnAfter = unsentTurn;
        next.headingSource = PoseSource::Odometry;
        if (distanceMm != 0) {
            next.positionSource = PoseSource::Odometry;
        }
    } else if (distanceMm != 0) {
        // A turn of an unknown heading is still unknown, and so is a drive.
        next.positionSource = PoseSource::Unknown;
    }
    if (!inMazeArea(squareAt(next.xMm, next.yMm))) {
        verdict.suspect = "odometry " + numberText(distanceMm) + " mm, " + numberText(rotationDeg) +
                          " degrees would take the robot out of any maze";
        ++counters_.suspectOdometry;
        return verdict;
    }
    unsentTurnDeg_ = unsentTurnAfter;
    rotationReported_ = true;
    setPose(next);
    verdict.poseChanged = true;
    return verdict;
}

PoseEstimator::Verdict PoseEstimator::applyDistanceOnly(double distanceMm, double timeS)
{
    Verdict verdict;
    if (refuseOdometry(distanceMm, 0.0, timeS, verdict)) {
        return verdict;
    }
    if (distanceMm == 0 && pose_) {
        return verdict;
    }
    Pose next = base(timeS);
    next.timeS = timeS;
    if (mode_ == Mode::Manual) {
        // It may have turned any time: where it drove is not known.
        next.headingDeg.reset();
        next.headingSource = PoseSource::Unknown;
    }
    if (!next.headingDeg) {
        next.positionSource = PoseSource::Unknown;
    } else {
        const double directionRad = *next.headingDeg * kDegToRad;
        next.xMm -= distanceMm * std::cos(directionRad);
        next.yMm -= distanceMm * std::sin(directionRad);
        next.positionSource = PoseSource::Odometry;
    }
    if (!inMazeArea(squareAt(next.xMm, next.yMm))) {
        verdict.suspect = "odometry " + numberText(distanceMm) + " mm would take the robot out of any maze";
        ++counters_.suspectOdometry;
        return verdict;
    }
    setPose(next);
    verdict.poseChanged = true;
    return verdict;
}

} // namespace ronny::pose
