// The three resynchronisation rules and the counters:
//  1. a byte that is not a known header -> unknown_header, skipped;
//  2. a complete frame with a map coordinate above 32 -> invalid_payload at
//     its header offset; decoding resumes at the byte after that header;
//  3. a frame incomplete at the end of input -> truncated (on finish).
#include <gtest/gtest.h>

#include <numeric>

#include "tests/protocol/event_log.hpp"
#include "tests/protocol/sample_streams.hpp"

namespace {

using namespace ronny::test;

const ronny_dialect kStandard = RONNY_DIALECT_STANDARD;

TEST(ResyncUnknownHeader, IsReportedAndSkipped)
{
    // 0x00 (control -> control) and 0x7f are no headers; 0x31 is.
    const DecodeResult result = decodeWhole(kStandard, {0x00, 0x7F, RONNY_HDR_AUTONOMOUS_MODE});
    const std::vector<Seen> expected = {
        error(RONNY_ERROR_UNKNOWN_HEADER, 0, 0x00),
        error(RONNY_ERROR_UNKNOWN_HEADER, 1, 0x7F),
        message(RONNY_MSG_AUTONOMOUS_MODE, 2, RONNY_HDR_AUTONOMOUS_MODE),
    };
    EXPECT_EQ(summarize(result.events), expected);
    EXPECT_EQ(result.events[0].frame, Bytes({0x00}));
    EXPECT_EQ(result.counters.errors[RONNY_ERROR_UNKNOWN_HEADER], 2u);
    EXPECT_EQ(result.counters.messages, 1u);
}

TEST(ResyncUnknownHeader, EveryUnknownByteIsOneError)
{
    Bytes unknown;
    for (unsigned byte = 0; byte < 256; ++byte)
        if (ronny_frame_length(kStandard, uint8_t(byte)) == 0)
            unknown.push_back(uint8_t(byte));
    // The 2015 table has 21 headers; this system adds the 2015
    // sound command 0xD1 and 0x36, 0x37, 0x38, 0xB1, 0xCA, 0xCB, 0xCC, and
    // the calibration's 0x39, 0x71, 0xCD, 0xCE, 0xD2, 0xD3.
    ASSERT_EQ(unknown.size(), 256u - 35u);
    const DecodeResult result = decodeWhole(kStandard, unknown);
    ASSERT_EQ(result.events.size(), unknown.size());
    for (size_t i = 0; i < unknown.size(); ++i)
        EXPECT_EQ(summarize(result.events)[i], error(RONNY_ERROR_UNKNOWN_HEADER, uint64_t(i), unknown[i]));
}

TEST(ResyncInvalidPayload, PayloadBytesAreScannedAgainAsHeaders)
{
    // mapped_wall with x = 0xC1 (193): invalid. 0xC1 is drive_forward and
    // 0x32 manual_mode, so both reappear as messages.
    const Bytes stream = {RONNY_HDR_MAPPED_WALL, RONNY_HDR_DRIVE_FORWARD, RONNY_HDR_MANUAL_MODE};
    const DecodeResult result = decodeWhole(kStandard, stream);
    const std::vector<Seen> expected = {
        error(RONNY_ERROR_INVALID_PAYLOAD, 0, RONNY_HDR_MAPPED_WALL),
        message(RONNY_MSG_DRIVE_FORWARD, 1, RONNY_HDR_DRIVE_FORWARD),
        message(RONNY_MSG_MANUAL_MODE, 2, RONNY_HDR_MANUAL_MODE),
    };
    EXPECT_EQ(summarize(result.events), expected);
    EXPECT_EQ(result.events[0].frame, stream); // the whole invalid frame
    EXPECT_EQ(result.counters.errors[RONNY_ERROR_INVALID_PAYLOAD], 1u);
    EXPECT_EQ(result.counters.messages, 2u);
}

// 33 is the first coordinate out of range, in x or y, for every coordinate
// message (0x30, 0x33, 0x34, 0x35).
TEST(ResyncInvalidPayload, CoordinateBoundaryForEveryCoordinateMessage)
{
    for (uint8_t header : {uint8_t(RONNY_HDR_POSITION), uint8_t(RONNY_HDR_MAPPED_SQUARE),
                           uint8_t(RONNY_HDR_MAPPED_WALL), uint8_t(RONNY_HDR_MAPPED_GOAL)}) {
        SCOPED_TRACE(int(header));
        const ronny_msg_id id = ronny_lookup(kStandard, header);
        EXPECT_EQ(summarize(decodeWhole(kStandard, {header, 32, 32}).events),
                  std::vector<Seen>({message(id, 0, header)}));
        // 0x21 (33) is not a header: it is skipped after the invalid frame.
        EXPECT_EQ(summarize(decodeWhole(kStandard, {header, 33, 0x00}).events),
                  std::vector<Seen>({error(RONNY_ERROR_INVALID_PAYLOAD, 0, header),
                                     error(RONNY_ERROR_UNKNOWN_HEADER, 1, 33),
                                     error(RONNY_ERROR_UNKNOWN_HEADER, 2, 0x00)}));
        EXPECT_EQ(summarize(decodeWhole(kStandard, {header, 0x00, 33}).events),
                  std::vector<Seen>({error(RONNY_ERROR_INVALID_PAYLOAD, 0, header),
                                     error(RONNY_ERROR_UNKNOWN_HEADER, 1, 0x00),
                                     error(RONNY_ERROR_UNKNOWN_HEADER, 2, 33)}));
        ronny_message out{};
        const uint8_t bad[] = {header, 33, 0};
        EXPECT_EQ(ronny_unpack(kStandard, bad, sizeof bad, &out), 0);
    }
}

// An invalid frame whose bytes are themselves invalid frames: each header
// gets its own invalid_payload, and the last one starts a frame that runs
// past the original bytes.
TEST(ResyncInvalidPayload, ChainedInvalidFramesAndAFrameReachingBeyond)
{
    const uint16_t mm[RONNY_IR_COUNT] = {0x3433, 0x3530, 1, 2, 3};
    // 30 33 34 35 | sensor relay with data 34 33 35 30 ..., packed in place
    // behind the four headers: one buffer, as the decoder receives it.
    constexpr size_t kHeaders = 4;
    uint8_t bytes[kHeaders + RONNY_MAX_FRAME] = {RONNY_HDR_POSITION, RONNY_HDR_MAPPED_SQUARE,
                                                 RONNY_HDR_MAPPED_WALL, RONNY_HDR_MAPPED_GOAL};
    uint8_t *const relay = bytes + kHeaders;
    ASSERT_EQ(ronny_pack_sensor_relay(relay, RONNY_MAX_FRAME, mm), size_t{RONNY_LEN_SENSOR_RELAY});
    const Bytes stream(bytes, relay + RONNY_LEN_SENSOR_RELAY);
    const DecodeResult result = decodeWhole(kStandard, stream);
    const std::vector<Seen> expected = {
        error(RONNY_ERROR_INVALID_PAYLOAD, 0, RONNY_HDR_POSITION),      // x=0x33
        error(RONNY_ERROR_INVALID_PAYLOAD, 1, RONNY_HDR_MAPPED_SQUARE), // x=0x34
        error(RONNY_ERROR_INVALID_PAYLOAD, 2, RONNY_HDR_MAPPED_WALL),   // x=0x35
        error(RONNY_ERROR_INVALID_PAYLOAD, 3, RONNY_HDR_MAPPED_GOAL),   // x=0xb0
        message(RONNY_MSG_SENSOR_RELAY, 4, RONNY_HDR_SENSOR_RELAY),
    };
    EXPECT_EQ(summarize(result.events), expected);
    EXPECT_EQ(result.events.back().frame, Bytes(relay, relay + RONNY_LEN_SENSOR_RELAY));
    EXPECT_EQ(result.counters.errors[RONNY_ERROR_INVALID_PAYLOAD], 4u);
}

TEST(ResyncInvalidPayload, ReplayedBytesCanStartAFrameCompletedLater)
{
    // position x=0x40 (invalid); 0x40 then starts sensor_readings whose
    // remaining data arrive in later bytes.
    Bytes stream = {RONNY_HDR_POSITION, RONNY_HDR_SENSOR_READINGS, 0x00};
    for (uint8_t i = 0; i < RONNY_LEN_SENSOR_READINGS - 2; ++i)
        stream.push_back(i);
    stream.push_back(RONNY_HDR_TAPE_FOUND);
    const DecodeResult result = decodeWhole(kStandard, stream);
    ASSERT_EQ(summarize(result.events),
              std::vector<Seen>({error(RONNY_ERROR_INVALID_PAYLOAD, 0, RONNY_HDR_POSITION),
                                 message(RONNY_MSG_SENSOR_READINGS, 1, RONNY_HDR_SENSOR_READINGS),
                                 message(RONNY_MSG_TAPE_FOUND, uint64_t(stream.size() - 1),
                                         RONNY_HDR_TAPE_FOUND)}));
    // Distances big-endian: 00 00 | 01 02 | 03 04 | 05 06 | 07 08.
    EXPECT_EQ(result.events[1].message.u.distances_mm[0], 0x0000);
    EXPECT_EQ(result.events[1].message.u.distances_mm[1], 0x0102);
    EXPECT_EQ(result.events[1].message.u.distances_mm[4], 0x0708);
}

TEST(ResyncTruncated, IncompleteFrameIsReportedOnFinish)
{
    ronny_decoder decoder;
    ronny_decoder_init(&decoder, kStandard);
    std::vector<LoggedEvent> events;
    const uint8_t partial[] = {RONNY_HDR_TAPE_FOUND, RONNY_HDR_SENSOR_RELAY, 0x01, 0x02};
    ronny_decoder_feed(&decoder, partial, sizeof partial,
                       [](void *context, const ronny_event *event) {
                           auto *list = static_cast<std::vector<LoggedEvent> *>(context);
                           LoggedEvent copy;
                           copy.kind = event->kind;
                           copy.error = event->error;
                           copy.offset = event->offset;
                           copy.header = event->header;
                           copy.frame.assign(event->frame, event->frame + event->length);
                           list->push_back(copy);
                       },
                       &events);
    // Before finish the relay is still waiting for its bytes.
    ASSERT_EQ(events.size(), 1u);
    EXPECT_EQ(ronny_decoder_in_frame(&decoder), 1);
    EXPECT_EQ(decoder.counters.errors[RONNY_ERROR_TRUNCATED], 0u);

    const DecodeResult result = decodeWhole(kStandard, Bytes(partial, partial + sizeof partial));
    EXPECT_EQ(summarize(result.events),
              std::vector<Seen>({message(RONNY_MSG_TAPE_FOUND, 0, RONNY_HDR_TAPE_FOUND),
                                 error(RONNY_ERROR_TRUNCATED, 1, RONNY_HDR_SENSOR_RELAY)}));
    EXPECT_EQ(result.events[1].frame, Bytes({RONNY_HDR_SENSOR_RELAY, 0x01, 0x02}));
    EXPECT_EQ(result.counters.errors[RONNY_ERROR_TRUNCATED], 1u);
}

TEST(ResyncTruncated, HeaderAloneAtTheEnd)
{
    const DecodeResult result = decodeWhole(kStandard, {RONNY_HDR_SET_KP});
    EXPECT_EQ(summarize(result.events),
              std::vector<Seen>({error(RONNY_ERROR_TRUNCATED, 0, RONNY_HDR_SET_KP)}));
}

TEST(ResyncTruncated, FinishResetsButOffsetsKeepCounting)
{
    ronny_decoder decoder;
    ronny_decoder_init(&decoder, kStandard);
    std::vector<Seen> seen;
    auto record = [](void *context, const ronny_event *event) {
        auto *list = static_cast<std::vector<Seen> *>(context);
        list->push_back(event->kind == RONNY_EVENT_ERROR
                            ? error(ronny_error_kind(event->error), event->offset, event->header)
                            : message(ronny_msg_id(event->message.id), event->offset, event->header));
    };
    ronny_decoder_feed_byte(&decoder, RONNY_HDR_POSITION, record, &seen);
    ronny_decoder_finish(&decoder, record, &seen);
    EXPECT_EQ(ronny_decoder_in_frame(&decoder), 0);
    ronny_decoder_finish(&decoder, record, &seen); // nothing more to report
    ronny_decoder_feed_byte(&decoder, RONNY_HDR_MANUAL_MODE, record, &seen);
    EXPECT_EQ(seen, std::vector<Seen>({error(RONNY_ERROR_TRUNCATED, 0, RONNY_HDR_POSITION),
                                       message(RONNY_MSG_MANUAL_MODE, 1, RONNY_HDR_MANUAL_MODE)}));
    EXPECT_EQ(decoder.counters.bytes, 2u);
}

TEST(ResyncTruncated, EmptyInputGivesNothing)
{
    const DecodeResult result = decodeWhole(kStandard, {});
    EXPECT_TRUE(result.events.empty());
    EXPECT_EQ(result.counters.bytes, 0u);
    EXPECT_EQ(result.counters.messages, 0u);
}

// Counters agree with the events, and every byte is accounted for exactly
// once (a message or truncated frame by its bytes, an unknown or invalid
// header by one byte).
TEST(Counters, AgreeWithTheEventsOfAMixedStream)
{
    for (ronny_dialect dialect : {RONNY_DIALECT_STANDARD, RONNY_DIALECT_2015}) {
        const Bytes stream = mixedStream(dialect);
        const DecodeResult result = decodeWhole(dialect, stream);
        uint64_t messages = 0, errors[RONNY_ERROR_KIND_COUNT] = {};
        size_t accounted = 0;
        uint64_t lastOffset = 0;
        for (size_t i = 0; i < result.events.size(); ++i) {
            const LoggedEvent &event = result.events[i];
            if (event.kind == RONNY_EVENT_MESSAGE)
                ++messages;
            else
                ++errors[event.error];
            accounted += bytesAccountedFor(event);
            if (i > 0) {
                EXPECT_GT(event.offset, lastOffset) << "events out of stream order";
            }
            lastOffset = event.offset;
        }
        EXPECT_EQ(result.counters.messages, messages);
        for (int kind = 0; kind < RONNY_ERROR_KIND_COUNT; ++kind)
            EXPECT_EQ(result.counters.errors[kind], errors[kind]);
        EXPECT_EQ(result.counters.bytes, stream.size());
        EXPECT_EQ(accounted, stream.size());
    }
}

TEST(Counters, ErrorNamesAreTheJsonKinds)
{
    EXPECT_STREQ(ronny_error_name(RONNY_ERROR_UNKNOWN_HEADER), "unknown_header");
    EXPECT_STREQ(ronny_error_name(RONNY_ERROR_INVALID_PAYLOAD), "invalid_payload");
    EXPECT_STREQ(ronny_error_name(RONNY_ERROR_TRUNCATED), "truncated");
}

} // namespace
