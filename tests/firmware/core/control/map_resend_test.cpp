// The whole map sent again at the end of a mission (control_map_resend.h).
#include <gtest/gtest.h>

#include <optional>

#include "core/bus/bus_address.h"
#include "tests/firmware/core/control/control_test_io.hpp"

using control_test::drawMap;
using control_test::Fixture;
using control_test::SentFrame;

namespace {

class MapResend : public ::testing::Test {
protected:
    void SetUp() override
    {
        control_map_init(&f.unit.map);
        // Rows 14..16, columns 15..17 around the start square (16,16).
        drawMap(f.unit.map, {"#.#", "?..", "#.#"}, 14, 15);
        control_map_resend_start(&resend, 0);
    }
    void tickAt(uint32_t now)
    {
        control_map_resend_tick(&resend, &f.unit.map, goal ? &*goal : nullptr, &f.unit.reporter, now);
    }
    // Ticks every 2 ms for a while; returns the frames sent meanwhile.
    std::vector<SentFrame> run(uint32_t from, uint32_t to)
    {
        f.rec.frames.clear();
        for (uint32_t now = from; now < to; now += 2)
            tickAt(now);
        return f.rec.frames;
    }
    Fixture f;
    control_map_resend resend{};
    std::optional<control_coordinate> goal;
};

std::vector<uint8_t> square(uint8_t header, uint8_t x, uint8_t y) { return {header, x, y}; }

// Row by row, every known square of rows and columns 1..31, 10 ms apart;
// the border ring, unmapped squares and the start area (17,16) are left out.
TEST_F(MapResend, SendsEveryKnownSquareRowByRow)
{
    goal = control_coordinate{14, 16};
    const std::vector<SentFrame> sent = run(0, 200);
    std::vector<std::vector<uint8_t>> expected = {
        square(0x34, 14, 15), square(0x33, 14, 16), square(0x34, 14, 17), square(0x33, 15, 16),
        square(0x33, 15, 17), square(0x34, 16, 15), square(0x33, 16, 16), square(0x34, 16, 17),
        square(0x35, 14, 16),
    };
    ASSERT_EQ(sent.size(), expected.size());
    for (size_t i = 0; i < sent.size(); ++i) {
        EXPECT_EQ(sent[i].bytes, expected[i]) << i;
        EXPECT_EQ(sent[i].address, BUS_ADDRESS_COMM);
    }
    EXPECT_FALSE(resend.active);
    EXPECT_TRUE(run(200, 400).empty());
}

TEST_F(MapResend, OneFrameEveryTenMilliseconds)
{
    EXPECT_EQ(run(0, 10).size(), 1u);
    EXPECT_EQ(run(10, 20).size(), 1u);
    EXPECT_EQ(run(20, 50).size(), 3u);
}

// A frame the bus refuses is tried again, not skipped.
TEST_F(MapResend, ARefusedSquareIsTriedAgain)
{
    f.rec.refuseFrames = true;
    EXPECT_TRUE(run(0, 30).empty());
    f.rec.refuseFrames = false;
    const std::vector<SentFrame> sent = run(30, 40);
    ASSERT_EQ(sent.size(), 1u);
    EXPECT_EQ(sent[0].bytes, square(0x34, 14, 15));
}

TEST_F(MapResend, WithoutAGoalTheMapAloneAndNothingWhenIdle)
{
    const std::vector<SentFrame> sent = run(0, 200);
    ASSERT_EQ(sent.size(), 8u);
    EXPECT_EQ(sent.back().bytes, square(0x34, 16, 17));
    control_map_resend_init(&resend);
    EXPECT_TRUE(run(200, 300).empty());
}

// In a mission: End starts it once the robot stands in the start area.
TEST(MapResendInAMission, EndStartsItAndANewStartStopsIt)
{
    Fixture f;
    control_mode_switch(&f.unit, CONTROL_MODE_AUTONOMOUS, f.now);
    control_start_button(&f.unit, f.now);
    f.unit.mission.position = control_map_start();
    f.unit.mission.heading = CONTROL_SOUTH;
    control_map_mark_drivable(&f.unit.map, control_map_start());
    f.unit.mission.state = CONTROL_MISSION_END;
    f.unit.mission.phase = 2; // driving out into the start area
    f.unit.motion.done = 1;
    f.rec.frames.clear();
    f.ticks(1);
    EXPECT_EQ(control_state(&f.unit), CONTROL_MISSION_DONE);
    EXPECT_TRUE(f.unit.resend.active);
    const std::vector<SentFrame> fanfare = f.rec.framesWith(RONNY_HDR_PLAY_SOUND);
    ASSERT_EQ(fanfare.size(), 1u);
    EXPECT_EQ(fanfare[0].bytes, std::vector<uint8_t>({0xD1, 2}));
    f.ticks(20);
    EXPECT_EQ(f.rec.framesWith(RONNY_HDR_MAPPED_SQUARE).size(), 1u); // the start square
    control_start_button(&f.unit, f.now);
    EXPECT_FALSE(f.unit.resend.active);
}

} // namespace
