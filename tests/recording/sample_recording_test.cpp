// The bundled sample recording: intact, and exactly the scripted session.
#include <gtest/gtest.h>

#include <set>

#include "recording/reader.hpp"
#include "recording/timed_decoder.hpp"
#include "recording/timed_event_json.hpp"
#include "tests/support/sample_session.hpp"

namespace ronny::recording {
namespace {

TEST(SampleRecording, IsIntactAndHoldsTheScriptedSession)
{
    const Recording read = readRecordingFile(RONNY_SAMPLE_RECORDING);
    ASSERT_TRUE(read.readable());
    EXPECT_TRUE(read.damage.empty());
    EXPECT_EQ(read.header->link, "serial");
    EXPECT_EQ(read.header->setting("baud"), "115200");
    const auto chunks = sample::sessionChunks();
    ASSERT_EQ(read.records.size(), chunks.size())
        << "regenerate it: cmake --build BUILD --target ronny_sample_recording";
    for (std::size_t i = 0; i < chunks.size(); ++i) {
        EXPECT_EQ(read.records[i].direction, chunks[i].direction) << i;
        EXPECT_EQ(read.records[i].timeUs, chunks[i].timeUs) << i;
        EXPECT_EQ(read.records[i].bytes, chunks[i].bytes) << i;
    }
}

TEST(SampleRecording, DecodesWithoutErrorsIntoARealisticMix)
{
    const Recording read = readRecordingFile(RONNY_SAMPLE_RECORDING);
    TimedDecoder decoder;
    std::vector<TimedEvent> events;
    for (const Record &record : read.records)
        decoder.feed(record, events);
    decoder.finish(events);
    std::set<std::string> rxTypes, txTypes;
    std::size_t relays = 0;
    uint64_t lastTime = 0;
    for (const TimedEvent &timed : events) {
        ASSERT_FALSE(timed.event.isError) << toJson(timed).dump();
        EXPECT_GE(timed.timeUs + 2000, lastTime); // in time order (a split frame may lag 1 ms)
        lastTime = std::max(lastTime, timed.timeUs);
        const std::string type = nameOf(timed.event.message);
        (timed.direction == Direction::Received ? rxTypes : txTypes).insert(type);
        relays += type == "sensor_relay";
    }
    EXPECT_EQ(relays, 99u); // 5 Hz from 0.2 s to 19.8 s
    for (const char *type : {"manual_mode", "autonomous_mode", "position", "mapped_square",
                             "mapped_wall", "mapped_goal", "tape_found", "odometry", "tape_reference"})
        EXPECT_TRUE(rxTypes.count(type)) << type;
    for (const char *type : {"drive_forward", "turn_left", "set_kp", "set_kd", "set_motor_trim",
                             "calibrate_tape_sensor"})
        EXPECT_TRUE(txTypes.count(type)) << type;
    EXPECT_GT(lastTime, 19000000u);
}

} // namespace
} // namespace ronny::recording
