#include "tests/support/manual_route.hpp"

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <optional>

#include "pose/pose.hpp"
#include "protocol/ronny_protocol.h"

namespace ronny::pose::test {

namespace {

// The station's teleop repeats a held key's command at 20 Hz.
constexpr double kRepeatS = 0.05;
constexpr double kStepS = 0.002;
constexpr double kMoveTimeoutS = 6.0;
// The corridor of 01-straight: column 16, from the start area (row 17) to
// the goal (row 11).
constexpr double kCorridorYMm = 16 * 400.0;
// Forward-left and forward-right drive one wheel at half the other's speed:
// a circle of radius (track / 2) * 3 = 94 mm.
constexpr double kArcRadiusMm = 62.5 / 2 * 3;
// What the robot goes on turning after the stop (its brake takes a moment).
constexpr double kTurnLeadDeg = 12.0;
constexpr double kDriveLeadMm = 15.0;
constexpr double kAlignWithinDeg = 3.0;

class Driver {
public:
    explicit Driver(RouteRobot &robot) : robot_(robot), start_(robot.nowS()) {}

    void stand(double seconds) { pass(seconds); }

    // Holds `header` until `done` says so; false when it took too long.
    bool hold(uint8_t header, const std::function<bool()> &done, const char *what)
    {
        if (!result_.failure.empty())
            return false;
        const double until = robot_.nowS() + kMoveTimeoutS;
        double nextRepeat = 0;
        while (!done()) {
            if (robot_.nowS() > until) {
                robot_.send(RONNY_HDR_STOP);
                result_.failure = what;
                return false;
            }
            if (robot_.nowS() >= nextRepeat) {
                robot_.send(header);
                nextRepeat = robot_.nowS() + kRepeatS;
            }
            pass(kStepS);
        }
        robot_.send(RONNY_HDR_STOP);
        pass(0.3);
        if (std::getenv("ROUTE_TRACE"))
            std::fprintf(stderr, "%6.2f %-28s x %6.0f y %6.0f h %5.1f turned %7.1f\n", robot_.nowS(), what,
                         robot_.truth().xMm, robot_.truth().yMm, robot_.truth().headingDeg, turned_);
        return true;
    }

    // Turns in place (or along an arc) by `degrees`, counter-clockwise
    // positive, as the true heading says.
    void turn(uint8_t header, double degrees, const char *what)
    {
        const double target = turned_ + degrees;
        const double lead = degrees > 0 ? kTurnLeadDeg : -kTurnLeadDeg;
        hold(header, [&] { return degrees > 0 ? turned_ >= target - lead : turned_ <= target - lead; }, what);
    }

    // Short taps until the heading is within kAlignWithinDeg of `heading`.
    // A tap too short for the motors is undone by the brake's reverse pulse
    // (the emulated chips' motors take longer to start than the
    // simulator's), so a tap that did not help is made longer.
    void align(double heading, const char *what)
    {
        if (!result_.failure.empty())
            return;
        double tapS = 0.012;
        for (int tap = 0; tap < 40 && result_.failure.empty(); ++tap) {
            const double off = degreesBetween(robot_.truth().headingDeg, heading);
            if (std::abs(off) <= kAlignWithinDeg)
                return;
            robot_.send(off > 0 ? RONNY_HDR_TURN_LEFT : RONNY_HDR_TURN_RIGHT);
            pass(std::abs(off) > 20 ? 2 * tapS : tapS);
            robot_.send(RONNY_HDR_STOP);
            pass(0.2);
            const double after = degreesBetween(robot_.truth().headingDeg, heading);
            if (std::abs(after) >= std::abs(off) - 0.2)
                tapS = std::min(0.08, tapS * 1.5);
            if (std::getenv("ROUTE_TRACE"))
                std::fprintf(stderr, "   tap %.0f ms: off %.1f -> %.1f\n", tapS * 1000, off, after);
        }
        result_.failure = what;
    }

    // Drives (forward or backward) until `coordinate` of the true position
    // passes `target` going the way `increasing` says.
    void driveTo(uint8_t header, double sim::MapPose::*coordinate, double target, bool increasing, const char *what)
    {
        const auto passed = [&] {
            const double now = robot_.truth().*coordinate;
            return increasing ? now >= target - kDriveLeadMm : now <= target + kDriveLeadMm;
        };
        hold(header, passed, what);
    }

    RouteResult finish()
    {
        result_.completed = result_.failure.empty();
        result_.seconds = robot_.nowS() - start_;
        return result_;
    }
    double elapsed() { return robot_.nowS() - start_; }

private:
    void pass(double seconds)
    {
        robot_.pass(seconds);
        const double heading = robot_.truth().headingDeg;
        if (lastHeading_)
            turned_ += degreesBetween(*lastHeading_, heading);
        lastHeading_ = heading;
    }

    RouteRobot &robot_;
    double start_;
    double turned_ = 0.0;
    std::optional<double> lastHeading_;
    RouteResult result_;
};

} // namespace

RouteResult driveManualRoute(RouteRobot &robot)
{
    using P = sim::MapPose;
    Driver d(robot);
    d.stand(1.0);
    // North up the corridor, then turns in place both ways.
    d.driveTo(RONNY_HDR_DRIVE_FORWARD, &P::xMm, 5400, false, "forward to row 13.5");
    d.turn(RONNY_HDR_TURN_LEFT, 450, "turn left 450 degrees");
    d.turn(RONNY_HDR_TURN_RIGHT, -450, "turn right 450 degrees");
    d.align(0, "face north");
    // A step east of the middle line, so that a circle to the left keeps its
    // centre on the line, clear of both walls.
    d.turn(RONNY_HDR_TURN_RIGHT, -90, "face east");
    d.align(270, "face east");
    d.driveTo(RONNY_HDR_DRIVE_FORWARD, &P::yMm, kCorridorYMm + kArcRadiusMm, true, "a step east");
    d.turn(RONNY_HDR_TURN_LEFT, 90, "face north again");
    d.align(0, "face north again");
    d.turn(RONNY_HDR_DRIVE_FORWARD_LEFT, 360, "a circle forward-left");
    d.align(0, "north after the circle");
    d.turn(RONNY_HDR_TURN_LEFT, 180, "face south");
    d.align(180, "face south");
    d.turn(RONNY_HDR_DRIVE_FORWARD_RIGHT, -360, "a circle forward-right");
    d.align(180, "south after the circle");
    d.turn(RONNY_HDR_TURN_RIGHT, -90, "face west");
    d.align(90, "face west");
    d.driveTo(RONNY_HDR_DRIVE_FORWARD, &P::yMm, kCorridorYMm, false, "back to the middle line");
    d.turn(RONNY_HDR_TURN_RIGHT, -90, "face north once more");
    d.align(0, "face north once more");
    // Backward, forward, and long turns.
    d.driveTo(RONNY_HDR_DRIVE_BACKWARD, &P::xMm, 6400, true, "backward to the entrance");
    d.driveTo(RONNY_HDR_DRIVE_FORWARD, &P::xMm, 4800, false, "forward to row 12");
    d.turn(RONNY_HDR_TURN_RIGHT, -720, "two turns right");
    d.turn(RONNY_HDR_TURN_LEFT, 720, "two turns left");
    d.align(0, "north at the far end");
    d.driveTo(RONNY_HDR_DRIVE_BACKWARD, &P::xMm, 6600, true, "backward to the start area");
    d.stand(std::max(0.5, 60.0 - d.elapsed()));
    return d.finish();
}

RouteResult driveThroughTheTurns(RouteRobot &robot)
{
    using P = sim::MapPose;
    // Map square x, y has its centre at (400 x, 400 y); the file's row r and
    // column c are map square (r + 10, c + 13) in this maze.
    const auto centre = [](int coordinate) { return coordinate * 400.0; };
    Driver d(robot);
    d.stand(1.0);
    d.driveTo(RONNY_HDR_DRIVE_FORWARD, &P::xMm, centre(15), false, "north to the first corner");
    d.turn(RONNY_HDR_TURN_LEFT, 90, "face west");
    d.align(90, "face west");
    d.driveTo(RONNY_HDR_DRIVE_FORWARD, &P::yMm, centre(14), false, "west to the second corner");
    d.turn(RONNY_HDR_TURN_RIGHT, -90, "face north");
    d.align(0, "face north");
    d.driveTo(RONNY_HDR_DRIVE_FORWARD, &P::xMm, centre(13), false, "north to the third corner");
    d.turn(RONNY_HDR_TURN_RIGHT, -90, "face east");
    d.align(270, "face east");
    d.driveTo(RONNY_HDR_DRIVE_FORWARD, &P::yMm, centre(18), true, "east along the long corridor");
    d.turn(RONNY_HDR_TURN_LEFT, 90, "face north at the end");
    d.align(0, "face north at the end");
    d.driveTo(RONNY_HDR_DRIVE_FORWARD, &P::xMm, centre(11), false, "north to the last corridor");
    d.turn(RONNY_HDR_TURN_LEFT, 90, "face west to the goal");
    d.align(90, "face west to the goal");
    d.driveTo(RONNY_HDR_DRIVE_FORWARD, &P::yMm, centre(15), false, "west towards the goal");
    d.stand(1.0);
    return d.finish();
}

} // namespace ronny::pose::test
