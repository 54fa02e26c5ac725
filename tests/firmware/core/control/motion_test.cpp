// Motion primitives: squares ended by odometry or the front wall, arcs
// through known corners, rotations,
// the front reading moved on by odometry, the heading hold and its learning.
#include <gtest/gtest.h>

#include "core/control/control_motion.h"

namespace {

class Motion : public ::testing::Test {
protected:
    void SetUp() override
    {
        control_motion_init(&m, nullptr);
        control_drive_init(&d);
        control_regulator_init(&r);
    }
    // Drives `mm` forward in 1 mm odometry steps, ticking in between;
    // front > 0: the front sensor reports that after every step.
    void roll(int mm, uint16_t front = 0)
    {
        for (int i = 0; i < mm && !m.done; ++i) {
            control_motion_odometry(&m, 1, 0);
            if (front) {
                control_motion_front(&m, front);
            }
            tick();
        }
    }
    // Drives `mm` forward toward a wall that stood wallMm ahead of the
    // front sensor at the start: the reading falls as the robot advances.
    void rollTowards(int mm, int wallMm)
    {
        for (int i = 0; i < mm && !m.done; ++i) {
            control_motion_odometry(&m, 1, 0);
            control_motion_front(&m, static_cast<uint16_t>(wallMm - m.odometry_mm));
            tick();
        }
    }
    // 0x41 counts counter-clockwise: a clockwise turn is negative there.
    void turnClockwise(int degrees) { control_motion_odometry(&m, 0, static_cast<int8_t>(-degrees)); }
    void tick()
    {
        now += 2;
        control_motion_tick(&m, &d, now);
        control_drive_tick(&d, 0);
    }
    void sides(uint16_t left, uint16_t right)
    {
        const uint16_t mm[RONNY_IR_COUNT] = {left, left, right, right, RONNY_IR_ABOVE_RANGE};
        control_regulator_sample(&r, mm);
    }
    control_motion m;
    control_drive d;
    control_regulator r;
    uint32_t now = 0;
};

TEST_F(Motion, FrontReadingIsMovedOnByTheOdometrySinceIt)
{
    control_motion_odometry(&m, 10, 0);
    control_motion_front(&m, 300); // 10 mm driven since the previous reading
    control_motion_odometry(&m, 20, 0);
    EXPECT_EQ(control_motion_front_now(&m), 300 - 20 - 10 / 2);
}

// The long-range sensor's whole range is a distance (up to 891 mm).
TEST_F(Motion, FarReadingsAreMovedOnTooButTheMarkersStay)
{
    control_motion_front(&m, 850);
    control_motion_odometry(&m, 50, 0);
    EXPECT_EQ(control_motion_front_now(&m), 800);
    control_motion_front(&m, RONNY_IR_ABOVE_RANGE);
    EXPECT_EQ(control_motion_front_now(&m), RONNY_IR_ABOVE_RANGE);
    control_motion_front(&m, RONNY_IR_BELOW_RANGE);
    EXPECT_EQ(control_motion_front_now(&m), RONNY_IR_BELOW_RANGE);
}

TEST_F(Motion, SquareEndsAfter400MillimetresAndRollsOn)
{
    control_motion_square(&m, &d, 0, CONTROL_SPEED_CRUISE);
    roll(399);
    EXPECT_FALSE(m.done);
    roll(1);
    EXPECT_TRUE(m.done);
    EXPECT_EQ(d.desired_speed, CONTROL_SPEED_CRUISE);
}

// Full speed until the active brake's stopping distance before the centre.
TEST_F(Motion, SquareWithStopAtEndBrakesAtTheMotorsLimit)
{
    control_motion_square(&m, &d, 1, CONTROL_SPEED_CRUISE);
    const int braking = CONTROL_SPEED_CRUISE * CONTROL_BRAKE_DISTANCE_MM_PER_100_PWM / 100 + CONTROL_BRAKE_LEAD_MM;
    roll(400 - braking - 1);
    EXPECT_FALSE(m.done);
    EXPECT_EQ(d.desired_speed, CONTROL_SPEED_CRUISE);
    roll(1);
    EXPECT_TRUE(m.done);
    EXPECT_EQ(m.advanced, 1);
    EXPECT_EQ(d.desired_speed, 0);
    EXPECT_EQ(d.current_speed, 0);
    EXPECT_EQ(d.brake_ticks_left, CONTROL_BRAKE_TICKS - 1); // one tick of it ran
    EXPECT_EQ(d.left.direction, CONTROL_MOTOR_BACKWARD); // the reverse pulse
    EXPECT_GT(d.left.pwm, 0);
}

TEST_F(Motion, FrontWallEndsTheSquareEarly)
{
    control_motion_square(&m, &d, 0, CONTROL_SPEED_CRUISE);
    roll(250);
    EXPECT_FALSE(m.done);
    control_motion_front(&m, 229);
    tick();
    EXPECT_TRUE(m.done);
    EXPECT_EQ(m.advanced, 1);
    EXPECT_EQ(d.desired_speed, 0); // a wall ahead: stop
}

TEST_F(Motion, FrontWallInTheFirstHalfMeansTheSquareWasNeverLeft)
{
    control_motion_square(&m, &d, 0, CONTROL_SPEED_CRUISE);
    roll(150);
    control_motion_front(&m, 229);
    tick();
    EXPECT_TRUE(m.done);
    EXPECT_EQ(m.advanced, 0);
    EXPECT_EQ(d.desired_speed, 0);
}

TEST_F(Motion, SquareIsNotStartedIntoAWall)
{
    control_motion_front(&m, 180);
    control_motion_square(&m, &d, 0, CONTROL_SPEED_CRUISE);
    tick();
    EXPECT_TRUE(m.done);
    EXPECT_EQ(m.advanced, 0);
    EXPECT_EQ(d.current_speed, 0);
}

TEST_F(Motion, SeenFrontWallLetsTheSquareRunLong)
{
    control_motion_square(&m, &d, 0, CONTROL_SPEED_CRUISE);
    roll(300);
    roll(120, 330); // 420 mm: odometry alone would have ended it
    EXPECT_FALSE(m.done);
    control_motion_front(&m, 229);
    tick();
    EXPECT_TRUE(m.done);
}

TEST_F(Motion, SeenFrontWallEndsTheSquareAtTheLatest150MillimetresLate)
{
    control_motion_square(&m, &d, 0, CONTROL_SPEED_CRUISE);
    roll(549, 260);
    EXPECT_FALSE(m.done);
    roll(1, 260);
    EXPECT_TRUE(m.done);
}

// The wall that closes the square reads 630 mm at its start: the square is
// measured by it from there, at full speed until the active brake stops the
// robot where the reading comes down to 230 mm.
TEST_F(Motion, TheWallOfThisSquareIsSeenFromItsStart)
{
    control_motion_square(&m, &d, 0, CONTROL_SPEED_CRUISE);
    rollTowards(300, 630);
    EXPECT_FALSE(m.done);
    EXPECT_EQ(d.desired_speed, CONTROL_SPEED_CRUISE); // 100 mm to the centre
    rollTowards(200, 630);
    EXPECT_TRUE(m.done);
    EXPECT_EQ(m.advanced, 1);
    // The brake began its stopping distance at full speed before 400 mm.
    const int braking = CONTROL_SPEED_CRUISE * CONTROL_BRAKE_DISTANCE_MM_PER_100_PWM / 100 + CONTROL_BRAKE_LEAD_MM;
    EXPECT_EQ(m.odometry_mm, 400 - braking);
    EXPECT_EQ(d.desired_speed, 0);
    EXPECT_EQ(d.current_speed, 0);
    EXPECT_GT(d.brake_ticks_left, 0); // the reverse pulse runs
}

// The wall one square farther comes into view (below 891 mm) while this
// square is driven; it is not this square's: the robot rolls on at 400 mm.
TEST_F(Motion, TheWallOfTheNextSquareDoesNotEndThisOne)
{
    control_motion_square(&m, &d, 0, CONTROL_SPEED_CRUISE);
    rollTowards(399, 1030);
    EXPECT_FALSE(m.done);
    EXPECT_EQ(d.desired_speed, CONTROL_SPEED_CRUISE);
    rollTowards(1, 1030);
    EXPECT_TRUE(m.done);
    EXPECT_EQ(m.advanced, 1);
    EXPECT_EQ(d.desired_speed, CONTROL_SPEED_CRUISE);
}

// A known corner on the move: the square before it hands over to the arc
// a radius (and the wheels' lag) before the corner's centre, slowing to the
// arc's speed on the way, without a stop.
TEST_F(Motion, SquareIntoAnArcHandsOverBeforeTheCentreWithoutStopping)
{
    control_motion_square_into_arc(&m, &d, CONTROL_SPEED_KNOWN);
    const int handover = CONTROL_SQUARE_MM - CONTROL_ARC_RADIUS_MM - CONTROL_ARC_LAG_MM;
    roll(handover - CONTROL_ARC_SLOW_MM - 1);
    EXPECT_EQ(d.desired_speed, CONTROL_SPEED_KNOWN);
    roll(1);
    EXPECT_EQ(d.desired_speed, CONTROL_SPEED_ARC);
    roll(CONTROL_ARC_SLOW_MM - 1);
    EXPECT_FALSE(m.done);
    roll(1);
    EXPECT_TRUE(m.done);
    EXPECT_EQ(m.advanced, 1);
    EXPECT_EQ(m.arc_after, 1);
    EXPECT_GT(d.current_speed, 0);
}

// The corner's far wall in view hands over where it says; a reading far
// closer than that wall (taken during a turn in place) does not.
TEST_F(Motion, TheCornersFarWallPlacesTheHandover)
{
    control_motion_square_into_arc(&m, &d, CONTROL_SPEED_KNOWN);
    control_motion_front(&m, 240); // a stale reading: 10 mm to a centre
    tick();
    EXPECT_FALSE(m.done);
    // The far wall 30 mm nearer than the odometry expects it.
    const int wallMm = CONTROL_SQUARE_FRONT_END_MM + CONTROL_SQUARE_MM - 30;
    const int handover = CONTROL_SQUARE_MM - CONTROL_ARC_RADIUS_MM - CONTROL_ARC_LAG_MM;
    rollTowards(handover - 30 - 1, wallMm);
    EXPECT_FALSE(m.done);
    rollTowards(1, wallMm);
    EXPECT_TRUE(m.done);
    EXPECT_EQ(m.arc_after, 1);
}

TEST_F(Motion, AStopRequestOnTheWayCancelsTheArc)
{
    control_motion_square_into_arc(&m, &d, CONTROL_SPEED_KNOWN);
    roll(50);
    control_motion_request_stop(&m);
    roll(400);
    EXPECT_TRUE(m.done);
    EXPECT_EQ(m.arc_after, 0);
    EXPECT_EQ(d.desired_speed, 0);
}

// The arc slows the inner wheel by its share and steers toward the heading
// the arc should have by now; it ends after a quarter circle, and the next
// square counts what the arc drove of it.
TEST_F(Motion, ArcSlowsTheInnerWheelAndHandsOverAfterAQuarterCircle)
{
    control_motion_arc(&m, &d, 1);
    EXPECT_EQ(m.heading_deg, 90);
    for (int i = 0; i < 60; ++i) {
        tick();
    }
    ASSERT_EQ(d.current_speed, CONTROL_SPEED_ARC);
    const int feed = CONTROL_SPEED_ARC * CONTROL_ARC_STEER_256 / 256;
    EXPECT_EQ(control_motion_steering(&m, &r, &d), -feed); // clockwise: the right wheel slower
    roll(CONTROL_ARC_LAG_MM + 100);
    // 100 mm into the arc it should have turned 28 degrees; 10 short, it steers harder.
    turnClockwise(100 * CONTROL_ARC_DEG_PER_MM_1024 / 1024 - 10);
    EXPECT_EQ(control_motion_steering(&m, &r, &d), -feed - 10 * CONTROL_HEADING_HOLD_PWM_PER_DEG);
    roll(CONTROL_ARC_LENGTH_MM);
    EXPECT_TRUE(m.done);
    EXPECT_EQ(m.kind, CONTROL_MOTION_IDLE);
    EXPECT_EQ(d.desired_speed, CONTROL_SPEED_ARC); // no stop
    control_motion_square(&m, &d, 0, CONTROL_SPEED_KNOWN);
    roll(CONTROL_SQUARE_MM - (CONTROL_ARC_RADIUS_MM - CONTROL_ARC_LAG_MM) - 1);
    EXPECT_FALSE(m.done);
    roll(1);
    EXPECT_TRUE(m.done);
}

TEST_F(Motion, ArcCounterClockwiseSlowsTheLeftWheel)
{
    control_motion_arc(&m, &d, 0);
    EXPECT_EQ(m.heading_deg, -90);
    for (int i = 0; i < 60; ++i) {
        tick();
    }
    EXPECT_EQ(control_motion_steering(&m, &r, &d), CONTROL_SPEED_ARC * CONTROL_ARC_STEER_256 / 256);
}

TEST_F(Motion, OdometryRotationIsCounterClockwiseTheHeadingClockwise)
{
    control_motion_odometry(&m, 0, 10); // 10 degrees to the left
    EXPECT_EQ(m.rotation_deg, -10);
}

TEST_F(Motion, RotationTurnsUntilTheHeadingAndSettles)
{
    control_motion_rotate_to(&m, &d, 90);
    EXPECT_EQ(m.heading_deg, 90);
    for (int i = 0; i < 10; ++i) {
        tick();
    }
    EXPECT_EQ(d.pattern, CONTROL_PATTERN_ROTATE_RIGHT);
    EXPECT_GT(d.current_speed, 0);
    for (int deg = 0; deg < 87 && !m.done; deg += 3) {
        turnClockwise(3);
        tick();
    }
    EXPECT_FALSE(m.done); // halting and settling first
    for (int i = 0; i < 100 && !m.done; ++i) {
        tick();
    }
    EXPECT_TRUE(m.done);
    EXPECT_TRUE(control_drive_stopped(&d));
}

// The brake is applied where the wheels, at the speed the drive's lag model
// gives them, stop on the heading: 3 degrees plus 0.1 degree per PWM.
TEST_F(Motion, RotationBrakesWhereTheWheelsStopOnTheHeading)
{
    control_motion_rotate_to(&m, &d, 90);
    for (int i = 0; i < 200; ++i) {
        tick();
    }
    ASSERT_EQ(d.current_speed, CONTROL_SPEED_ROTATE);
    const int speed = (d.left_speed_256 + (d.right_speed_256 < 0 ? -d.right_speed_256 : d.right_speed_256)) / 512;
    ASSERT_GT(speed, CONTROL_SPEED_ROTATE - 2); // the wheels have caught up
    const int braking = CONTROL_ROTATE_TOLERANCE_DEG + speed * CONTROL_ROTATE_BRAKE_DEG_PER_100_PWM / 100;
    turnClockwise(90 - braking - 1); // one degree more to go than the brake needs
    tick();
    EXPECT_GT(d.desired_speed, 0);
    turnClockwise(1);
    tick();
    EXPECT_EQ(d.desired_speed, 0);
    EXPECT_GT(d.brake_ticks_left, 0);
    EXPECT_FALSE(m.done);
}

// A correction of a few degrees is not cut before the wheels move: the brake
// point follows their modelled speed, not the PWM just commanded.
TEST_F(Motion, SmallCorrectionTurnsUntilTheWheelsMove)
{
    control_motion_rotate_to(&m, &d, 8);
    tick();
    tick();
    tick();
    EXPECT_EQ(d.pattern, CONTROL_PATTERN_ROTATE_RIGHT);
    EXPECT_GT(d.desired_speed, 0); // 8 degrees to go, the wheels still slow
}

TEST_F(Motion, RotationCorrectsAnOvershoot)
{
    control_motion_rotate_to(&m, &d, -90);
    tick();
    turnClockwise(-100); // far past the target
    for (int i = 0; i < 200; ++i) {
        tick();
    }
    EXPECT_FALSE(m.done);
    EXPECT_EQ(d.pattern, CONTROL_PATTERN_ROTATE_RIGHT);
}

TEST_F(Motion, SteeringUsesTheRegulatorBesideAWall)
{
    control_motion_square(&m, &d, 0, 100);
    for (int i = 0; i < 60; ++i) {
        tick();
    }
    sides(180, 140); // e = 40
    control_motion_odometry(&m, 0, 20); // heading far off: ignored beside walls
    EXPECT_EQ(control_motion_steering(&m, &r, &d), control_regulator_output(&r, 100));
}

TEST_F(Motion, HeadingHoldSteersWithoutWalls)
{
    control_motion_square(&m, &d, 0, 100);
    for (int i = 0; i < 60; ++i) {
        tick();
    }
    sides(RONNY_IR_ABOVE_RANGE, RONNY_IR_ABOVE_RANGE);
    turnClockwise(5); // 5 degrees too far clockwise
    EXPECT_EQ(control_motion_steering(&m, &r, &d), 5 * CONTROL_HEADING_HOLD_PWM_PER_DEG);
    turnClockwise(60); // limited to v / 2
    EXPECT_EQ(control_motion_steering(&m, &r, &d), 50);
}

TEST_F(Motion, HeadingHoldReversedSlowsTheOtherMotor)
{
    control_motion_straight(&m, &d, -300, CONTROL_SPEED_STRAIGHT);
    for (int i = 0; i < 60; ++i) {
        tick();
    }
    turnClockwise(5);
    EXPECT_EQ(control_motion_steering(&m, &r, &d), -5 * CONTROL_HEADING_HOLD_PWM_PER_DEG);
}

TEST_F(Motion, HeldHeadingFollowsTheWallsSlowly)
{
    control_motion_square(&m, &d, 0, 100);
    for (int i = 0; i < 60; ++i) {
        tick();
    }
    turnClockwise(8); // odometry says 8 degrees; the walls say straight
    sides(140, 140);
    control_motion_learn_heading(&m, &r, &d);
    EXPECT_EQ(m.heading_deg, 1);
    for (int i = 0; i < 60; ++i) {
        sides(140, 140);
        control_motion_learn_heading(&m, &r, &d);
    }
    EXPECT_EQ(m.heading_deg, 8);
}

TEST_F(Motion, HeadingIsNotLearnedWithOneWall)
{
    control_motion_square(&m, &d, 0, 100);
    for (int i = 0; i < 60; ++i) {
        tick();
    }
    turnClockwise(8);
    for (int i = 0; i < 60; ++i) {
        sides(140, RONNY_IR_ABOVE_RANGE);
        control_motion_learn_heading(&m, &r, &d);
    }
    EXPECT_EQ(m.heading_deg, 0);
}

// Braked at the end of the distance, done once the reverse pulse is over.
TEST_F(Motion, StraightBackwardStopsAfterTheDistance)
{
    control_motion_straight(&m, &d, -100, CONTROL_SPEED_STRAIGHT);
    int driven = 0;
    while (d.brake_ticks_left == 0 && driven < 100) {
        control_motion_odometry(&m, -1, 0);
        ++driven;
        tick();
    }
    // The brake began its stopping distance at full speed before the end.
    EXPECT_GT(driven, 100 - (CONTROL_SPEED_STRAIGHT * CONTROL_BRAKE_DISTANCE_MM_PER_100_PWM / 100 +
                             CONTROL_BRAKE_LEAD_MM) - 1);
    EXPECT_LT(driven, 100);
    EXPECT_FALSE(m.done);
    EXPECT_EQ(d.left.direction, CONTROL_MOTOR_FORWARD); // the reverse pulse of a backward move
    for (int i = 0; i < 100 && !m.done; ++i) {
        tick();
    }
    EXPECT_TRUE(m.done);
    EXPECT_TRUE(control_drive_stopped(&d));
}

TEST_F(Motion, WaitEndsAtItsTime)
{
    control_motion_wait(&m, &d, now, 100);
    for (int i = 0; i < 49; ++i) {
        tick();
    }
    EXPECT_FALSE(m.done);
    tick();
    EXPECT_TRUE(m.done);
}

} // namespace
