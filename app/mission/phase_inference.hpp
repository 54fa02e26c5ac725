// The mission phase of a robot that does not report it (the 2015 dialect:
// no 0x37), worked out from what it does send. The rules, in order of the
// mission (docs/mission.md, "Inferred phases", has them with the reasons):
//
//   0x32 manual mode                  manual (aborted_manual_switch first if
//                                     a mission ran)
//   0x31 autonomous mode              idle: armed; the 2015 robot sends it once,
//                                     at the start button
//   idle, armed: the first motion     enter_maze, begun at the 0x31 (the start
//   (odometry, a position)            button) when it came within 10 s
//   enter_maze: a position or an      search
//   explored square
//   search: the goal (0x35)           return
//   return: the start square          grab_package
//   grab_package: a position after    navigate_to_goal, begun where the drive
//   the excursion (400 mm driven)     to it began (after the last pause), at
//                                     most a square's odometry before it
//   navigate_to_goal: the goal square drop_package
//   drop_package: the next position   end (it backed out of the goal)
//   end: the start area's position,   done
//   or the map sent again (six map
//   squares known already in a row,
//   none the robot's own square, with
//   no position between: the 2015 End
//   state's resend)
//   search/return: the map resend     done (the search ended without a goal)
//
// Every change comes out with the time it began and the square the robot
// was last known in.
#ifndef RONNY_MISSION_PHASE_INFERENCE_HPP
#define RONNY_MISSION_PHASE_INFERENCE_HPP

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "mission/odometer.hpp"
#include "mission/phase.hpp"
#include "protocol/ronny_message.hpp"

namespace ronny::mission {

struct PhaseChange {
    uint64_t timeUs = 0; // when the phase began
    Phase phase = Phase::IDLE;
    Square square;       // where the robot was (its last position)
};

class PhaseInference {
public:
    // A 0x31 this long before the first motion is the start button.
    static constexpr uint64_t kArmedWindowUs = 10'000'000;
    // The grab's excursion: out of the start square and back.
    static constexpr double kGrabExcursionMm = 400.0;
    // The square driven from the grab to the first position after it.
    static constexpr double kSquareMm = 400.0;
    // Squares sent again in a row without a position: the End state's map resend.
    static constexpr int kResendRun = 6;

    // One message the robot sent at timeUs; appends the phase changes it
    // implies (none, one, or two for an abort by the switch).
    void apply(uint64_t timeUs, const ronny::Message &message, std::vector<PhaseChange> &out);
    Phase phase() const { return phase_; }
    void clear();

private:
    enum class Cell : uint8_t { Unknown, Drivable, Wall };
    static constexpr int kMapSize = RONNY_MAP_MAX_COORDINATE + 1;

    void change(uint64_t timeUs, Phase phase, std::vector<PhaseChange> &out);
    void onMotion(uint64_t timeUs, std::vector<PhaseChange> &out);
    void onPosition(uint64_t timeUs, Square square, std::vector<PhaseChange> &out);
    void onMapSquare(uint64_t timeUs, Square square, Cell cell, std::vector<PhaseChange> &out);
    void onOdometry(uint64_t timeUs, int distanceMm, uint64_t longestRelayUs, std::vector<PhaseChange> &out);
    // When the drive that ended at timeUs began (timeUs without odometry).
    uint64_t squareDriveBegan(uint64_t timeUs, uint64_t notBeforeUs) const;

    Phase phase_ = Phase::IDLE;
    std::optional<uint64_t> armedUs_; // the latest 0x31
    Square position_ = kStartArea;
    std::optional<Square> goal_;
    double drivenSinceGrabMm_ = 0;
    uint64_t grabBeganUs_ = 0;
    Odometer odometer_;
    bool odometrySeen_ = false;
    int resendRun_ = 0;
    uint64_t resendBeganUs_ = 0;
    std::array<std::array<Cell, kMapSize>, kMapSize> map_{};
};

} // namespace ronny::mission

#endif
