// What the simulated robot tells the PC and plays besides the map: the
// regulator settings, the bus health, the buzzer, and the map again at the end.
#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "sim/mission_run.hpp"
#include "sim/simulation.hpp"
#include "tests/firmware/sim/sim_test_mazes.hpp"

extern "C" {
#include "core/control/mission/mission.h"
#include "protocol/ronny_protocol.h"
}

using namespace ronny::sim;
using ronny::sim::test::straightCorridor;

namespace {

// Every message of a byte stream, in order.
std::vector<ronny_message> decodeAll(const std::vector<uint8_t> &bytes)
{
    std::vector<ronny_message> messages;
    ronny_decoder decoder;
    ronny_decoder_init(&decoder, RONNY_DIALECT_STANDARD);
    ronny_decoder_feed(
        &decoder, bytes.data(), bytes.size(),
        [](void *context, const ronny_event *event) {
            if (event->kind == RONNY_EVENT_MESSAGE)
                static_cast<std::vector<ronny_message> *>(context)->push_back(event->message);
        },
        &messages);
    return messages;
}

std::vector<ronny_message> only(const std::vector<ronny_message> &messages, ronny_msg_id id)
{
    std::vector<ronny_message> found;
    for (const ronny_message &message : messages)
        if (message.id == id)
            found.push_back(message);
    return found;
}

void send(Simulation &sim, size_t length, const uint8_t *frame) { sim.pcWrite(frame, length); }

} // namespace

TEST(SimulationReports, RegulatorSettingsAfterPowerOnOnRequestAndAfterAChange)
{
    Simulation sim(straightCorridor());
    sim.runUntil(500 * kMillisecond);
    uint8_t frame[RONNY_MAX_FRAME];
    send(sim, ronny_pack_request_regulator_settings(frame, sizeof frame), frame);
    sim.step(100 * kMillisecond);
    send(sim, ronny_pack_set_kd(frame, sizeof frame, 150), frame);
    sim.step(100 * kMillisecond);
    const auto reports = only(decodeAll(sim.pcRead()), RONNY_MSG_REGULATOR_SETTINGS);
    ASSERT_EQ(reports.size(), 3u);
    for (size_t i = 0; i < 2; ++i) {
        EXPECT_EQ(reports[i].u.regulator.kp_byte, 100);
        EXPECT_EQ(reports[i].u.regulator.kd_byte, 145);
        EXPECT_EQ(reports[i].u.regulator.trim, 4);
    }
    EXPECT_EQ(reports[2].u.regulator.kd_byte, 150);
}

TEST(SimulationReports, BusHealthOnceASecond)
{
    Simulation sim(straightCorridor());
    sim.runUntil(3500 * kMillisecond);
    const auto health = only(decodeAll(sim.pcRead()), RONNY_MSG_BUS_HEALTH);
    ASSERT_EQ(health.size(), 3u);
    // A quiet robot on a healthy bus: nothing lost.
    EXPECT_EQ(health.back().u.bus_health.dropped_frames, 0);
    EXPECT_EQ(health.back().u.bus_health.uart_overruns, 0);
}

// The PC may not play the buzzer: 0xD1 from the PC is dropped.
TEST(SimulationReports, ThePcCannotPlayTheBuzzer)
{
    Simulation sim(straightCorridor());
    sim.runUntil(100 * kMillisecond);
    uint8_t frame[RONNY_MAX_FRAME];
    send(sim, ronny_pack_play_sound(frame, sizeof frame, RONNY_SOUND_TUNE_SIREN), frame);
    sim.step(200 * kMillisecond);
    EXPECT_EQ(sim.buzzerHz(), 0);
}

// A whole mission: the siren from the grab to the drop, then silence, the
// fanfare once the robot is home, and the whole map a second time.
TEST(SimulationReports, TheMissionSoundsAndTheMapIsSentAgainAtTheEnd)
{
    std::set<uint16_t> tonesBeforeGrab, tonesCarrying, tonesAfterDrop, tonesDone;
    bool grabbed = false, dropping = false, dropped = false;
    const MissionRun run = runMission(straightCorridor(), {}, [&](const Simulation &sim) {
        const int state = sim.missionState();
        grabbed = grabbed || state == CONTROL_MISSION_GRAB_PACKAGE;
        const bool inDrop = state == CONTROL_MISSION_DROP_PACKAGE;
        dropped = dropped || (dropping && !inDrop); // the drive home after the drop
        dropping = dropping || inDrop;
        if (!grabbed)
            tonesBeforeGrab.insert(sim.buzzerHz());
        else if (state == CONTROL_MISSION_DONE)
            tonesDone.insert(sim.buzzerHz());
        else if (dropped)
            tonesAfterDrop.insert(sim.buzzerHz());
        else if (!inDrop)
            tonesCarrying.insert(sim.buzzerHz());
    });
    ASSERT_TRUE(run.report.success());
    EXPECT_EQ(tonesBeforeGrab, std::set<uint16_t>({0}));
    EXPECT_TRUE(tonesCarrying.count(932) && tonesCarrying.count(698)); // the siren
    EXPECT_EQ(tonesAfterDrop, std::set<uint16_t>({0}));
    EXPECT_TRUE(tonesDone.count(392) && tonesDone.count(784)); // the fanfare

    const auto messages = decodeAll(run.pcStream);
    const auto squares = only(messages, RONNY_MSG_MAPPED_SQUARE);
    const auto walls = only(messages, RONNY_MSG_MAPPED_WALL);
    // Six squares and the goal in the corridor: each reported live, then again.
    std::multiset<std::pair<int, int>> squareCount;
    for (const ronny_message &m : squares)
        squareCount.insert({m.u.coordinates.x, m.u.coordinates.y});
    std::set<std::pair<int, int>> distinct(squareCount.begin(), squareCount.end());
    EXPECT_EQ(distinct.size(), 6u);
    for (const auto &square : distinct)
        EXPECT_EQ(squareCount.count(square), 2u) << square.first << "," << square.second;
    EXPECT_EQ(walls.size() % 2, 0u);
    EXPECT_EQ(only(messages, RONNY_MSG_MAPPED_GOAL).size(), 2u);
}
