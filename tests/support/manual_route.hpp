// The scripted manual drives of the truth tests: forward, turns in place both
// ways, arcs both ways (forward-left and forward-right: a circle of about
// 94 mm), backward, and standing still, about 60 s in all, in the corridor
// of resources/mazes/01-straight.txt. The driver watches the robot as a
// person at the track would (the simulator's true pose) to know when a move
// is done, and sends what the station's teleop sends: a drive command every
// 50 ms while a key is held, the stop when it is let go. The estimate under
// test never sees the truth.
#ifndef RONNY_TESTS_SUPPORT_MANUAL_ROUTE_HPP
#define RONNY_TESTS_SUPPORT_MANUAL_ROUTE_HPP

#include <cstdint>
#include <string>

#include "sim/robot_frame.hpp"

namespace ronny::pose::test {

// The robot as the driver sees and steers it.
class RouteRobot {
public:
    virtual ~RouteRobot() = default;
    // Seconds on the robot's clock.
    virtual double nowS() = 0;
    // Sends one frame of one byte (a drive command, the stop).
    virtual void send(uint8_t header) = 0;
    // Lets `seconds` pass, taking in what the robot sends meanwhile.
    virtual void pass(double seconds) = 0;
    // Where the robot truly is now.
    virtual sim::MapPose truth() = 0;
};

struct RouteResult {
    bool completed = false; // every move ended as planned, in time
    std::string failure;    // the move that did not, when one did not
    double seconds = 0.0;   // how long the route took
};

RouteResult driveManualRoute(RouteRobot &robot);

// A drive through the corners of resources/mazes/02-turns.txt: from the
// start area north, west, north, east along a long corridor, north, and
// west towards the goal, turning in place at each corner (about 40 s): the
// route of the station's own mapping test.
RouteResult driveThroughTheTurns(RouteRobot &robot);

} // namespace ronny::pose::test

#endif
