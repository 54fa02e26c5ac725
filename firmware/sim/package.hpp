// The package (an empty drink carton): it waits in the start area until the
// claw closes there (the rules allow loading it by hand), rides in the claw,
// and lies on the floor where the claw opens.
#ifndef RONNY_SIM_PACKAGE_HPP
#define RONNY_SIM_PACKAGE_HPP

#include "sim/maze.hpp"
#include "sim/plane.hpp"

namespace ronny::sim {

enum class PackagePlace { StartArea, InClaw, OnFloor };

class Package {
public:
    // clawPoint: where the claw is when it moves; inStartArea: whether that point is in the start area.
    void clawClosed(Point clawPoint, bool inStartArea);
    void clawOpened(Point clawPoint);

    PackagePlace place() const { return place_; }
    // Where it lies (valid for OnFloor).
    Point position() const { return position_; }
    int drops() const { return drops_; }
    // The claw closed on it in the start area (the rules' autonomous pick-up).
    bool pickedUp() const { return pickedUp_; }

private:
    PackagePlace place_ = PackagePlace::StartArea;
    Point position_;
    int drops_ = 0;
    bool pickedUp_ = false;
};

} // namespace ronny::sim

#endif
