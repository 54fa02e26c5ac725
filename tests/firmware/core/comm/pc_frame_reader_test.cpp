#include <gtest/gtest.h>

#include <vector>

#include "core/comm/pc_frame_reader.h"

namespace {

class PcFrameReaderTest : public ::testing::Test {
protected:
    void SetUp() override { pc_frame_reader_init(&reader); }

    // Feeds bytes at one time; returns the frames completed.
    std::vector<std::vector<uint8_t>> feed(const std::vector<uint8_t> &bytes, uint32_t now_ms = 0)
    {
        std::vector<std::vector<uint8_t>> frames;
        for (uint8_t byte : bytes) {
            if (pc_frame_reader_byte(&reader, byte, now_ms)) {
                frames.emplace_back(reader.frame, reader.frame + reader.length);
            }
        }
        return frames;
    }

    pc_frame_reader reader{};
};

TEST_F(PcFrameReaderTest, OneByteCommands)
{
    auto frames = feed({RONNY_HDR_DRIVE_FORWARD, RONNY_HDR_TURN_LEFT});
    ASSERT_EQ(frames.size(), 2u);
    EXPECT_EQ(frames[0], std::vector<uint8_t>{RONNY_HDR_DRIVE_FORWARD});
    EXPECT_EQ(frames[1], std::vector<uint8_t>{RONNY_HDR_TURN_LEFT});
}

// KP, KD, trim: two-byte frames; the data byte may look like any header.
TEST_F(PcFrameReaderTest, TwoByteFramesCarryAnyDataByte)
{
    auto frames = feed({RONNY_HDR_SET_KP, 100, RONNY_HDR_SET_KD, RONNY_HDR_DRIVE_FORWARD,
                        RONNY_HDR_SET_MOTOR_TRIM, 0xFB});
    ASSERT_EQ(frames.size(), 3u);
    EXPECT_EQ(frames[0], (std::vector<uint8_t>{RONNY_HDR_SET_KP, 100}));
    EXPECT_EQ(frames[1], (std::vector<uint8_t>{RONNY_HDR_SET_KD, RONNY_HDR_DRIVE_FORWARD}));
    EXPECT_EQ(frames[2], (std::vector<uint8_t>{RONNY_HDR_SET_MOTOR_TRIM, 0xFB}));
    EXPECT_EQ(reader.counters.bytes_dropped, 0u);
}

TEST_F(PcFrameReaderTest, NonPcHeadersAreDroppedOneByOne)
{
    // A robot-side header, an unknown byte, 'x', then a real command: only
    // the command survives.
    auto frames = feed({RONNY_HDR_SENSOR_READINGS, RONNY_HDR_POSITION, 0x00, 'x',
                        RONNY_HDR_CALIBRATE_TAPE_SENSOR});
    ASSERT_EQ(frames.size(), 1u);
    EXPECT_EQ(frames[0], std::vector<uint8_t>{RONNY_HDR_CALIBRATE_TAPE_SENSOR});
    EXPECT_EQ(reader.counters.bytes_dropped, 4u);
    EXPECT_EQ(reader.counters.frames, 1u);
}

// The 2015 terminal keys are drive commands where a header is expected.
TEST_F(PcFrameReaderTest, TerminalKeysAreDriveCommands)
{
    auto frames = feed({'w', 'd', 'a', 's', 'e', 'q'});
    const std::vector<std::vector<uint8_t>> expected = {
        {RONNY_HDR_DRIVE_FORWARD},       {RONNY_HDR_TURN_RIGHT},          {RONNY_HDR_TURN_LEFT},
        {RONNY_HDR_DRIVE_BACKWARD},      {RONNY_HDR_DRIVE_FORWARD_RIGHT}, {RONNY_HDR_DRIVE_FORWARD_LEFT},
    };
    EXPECT_EQ(frames, expected);
    EXPECT_EQ(reader.counters.bytes_dropped, 0u);
}

// Inside a frame a key's byte is data: KP byte 'w' (119) is KP 3808.
TEST_F(PcFrameReaderTest, AKeyInsideAFrameIsData)
{
    auto frames = feed({RONNY_HDR_SET_KP, 'w', 'a'});
    ASSERT_EQ(frames.size(), 2u);
    EXPECT_EQ(frames[0], (std::vector<uint8_t>{RONNY_HDR_SET_KP, 'w'}));
    EXPECT_EQ(frames[1], std::vector<uint8_t>{RONNY_HDR_TURN_LEFT});
}

// The sound command has PC bits but is the control unit's: never from the PC.
TEST_F(PcFrameReaderTest, TheSoundCommandIsNotTakenFromThePc)
{
    auto frames = feed({RONNY_HDR_PLAY_SOUND, RONNY_SOUND_TUNE_SIREN});
    EXPECT_TRUE(frames.empty());
    EXPECT_EQ(reader.counters.bytes_dropped, 2u); // 0xD1, then 0x01 (no header either)
}

TEST_F(PcFrameReaderTest, StalledFrameTimesOut)
{
    EXPECT_TRUE(feed({RONNY_HDR_SET_KP}, 1000).empty());
    // The data byte never came; 0xC1 long after is a new command, not KP data.
    auto frames = feed({RONNY_HDR_DRIVE_FORWARD}, 1000 + PC_FRAME_TIMEOUT_MS + 1);
    ASSERT_EQ(frames.size(), 1u);
    EXPECT_EQ(frames[0], std::vector<uint8_t>{RONNY_HDR_DRIVE_FORWARD});
    EXPECT_EQ(reader.counters.frames_timed_out, 1u);
    EXPECT_EQ(reader.counters.bytes_dropped, 1u);
}

TEST_F(PcFrameReaderTest, DataWithinTheTimeoutCompletesTheFrame)
{
    feed({RONNY_HDR_SET_KD}, 1000);
    auto frames = feed({145}, 1000 + PC_FRAME_TIMEOUT_MS);
    ASSERT_EQ(frames.size(), 1u);
    EXPECT_EQ(frames[0], (std::vector<uint8_t>{RONNY_HDR_SET_KD, 145}));
}

TEST_F(PcFrameReaderTest, ExpireWithoutBytes)
{
    feed({RONNY_HDR_SET_MOTOR_TRIM}, 0);
    pc_frame_reader_expire(&reader, PC_FRAME_TIMEOUT_MS);
    EXPECT_EQ(reader.counters.frames_timed_out, 0u);
    pc_frame_reader_expire(&reader, PC_FRAME_TIMEOUT_MS + 1);
    EXPECT_EQ(reader.counters.frames_timed_out, 1u);
    EXPECT_EQ(reader.expected, 0);
}

} // namespace
