// Header bit fields XXYYZZZZ (sender bits 7-6, receiver 5-4, type 3-0) and
// the module codes 00 control, 01 sensor, 10 comm, 11 PC, checked against
// every entry of the message table.
#include <gtest/gtest.h>

#include <string>

#include "protocol/ronny_protocol.h"

namespace {

TEST(ModuleCodes, MatchTheSpecification)
{
    EXPECT_EQ(RONNY_MODULE_CONTROL, 0);
    EXPECT_EQ(RONNY_MODULE_SENSOR, 1);
    EXPECT_EQ(RONNY_MODULE_COMM, 2);
    EXPECT_EQ(RONNY_MODULE_PC, 3);
}

TEST(ModuleCodes, HaveTheJsonNames)
{
    EXPECT_EQ(std::string(ronny_module_name(RONNY_MODULE_CONTROL)), "control");
    EXPECT_EQ(std::string(ronny_module_name(RONNY_MODULE_SENSOR)), "sensor");
    EXPECT_EQ(std::string(ronny_module_name(RONNY_MODULE_COMM)), "comm");
    EXPECT_EQ(std::string(ronny_module_name(RONNY_MODULE_PC)), "pc");
    EXPECT_EQ(std::string(ronny_module_name(4)), "?");
}

// The bit positions, with headers taken from the 2015 table (2015 system
// section 2.2).
TEST(HeaderBits, SenderReceiverTypeArePlacedAsSpecified)
{
    EXPECT_EQ(ronny_header_make(RONNY_MODULE_COMM, RONNY_MODULE_PC, 0), 0xB0);
    EXPECT_EQ(ronny_header_make(RONNY_MODULE_PC, RONNY_MODULE_SENSOR, 0), 0xD0);
    EXPECT_EQ(ronny_header_make(RONNY_MODULE_CONTROL, RONNY_MODULE_PC, 5), 0x35);
    EXPECT_EQ(ronny_header_make(RONNY_MODULE_PC, RONNY_MODULE_CONTROL, 9), 0xC9);
    EXPECT_EQ(ronny_header_sender(0x70), RONNY_MODULE_SENSOR);
    EXPECT_EQ(ronny_header_receiver(0x70), RONNY_MODULE_PC);
    EXPECT_EQ(ronny_header_type(0x42), 2u);
}

TEST(HeaderBits, SplitAndBuildAreInverseForEveryByte)
{
    for (unsigned byte = 0; byte < 256; ++byte) {
        const uint8_t header = static_cast<uint8_t>(byte);
        SCOPED_TRACE(byte);
        EXPECT_EQ(unsigned(ronny_header_sender(header)), byte >> 6);
        EXPECT_EQ(unsigned(ronny_header_receiver(header)), (byte >> 4) & 3u);
        EXPECT_EQ(ronny_header_type(header), byte & 15u);
        EXPECT_EQ(RONNY_HEADER_SENDER(header), byte >> 6);
        EXPECT_EQ(RONNY_HEADER_RECEIVER(header), (byte >> 4) & 3u);
        EXPECT_EQ(RONNY_HEADER_TYPE(header), byte & 15u);
        EXPECT_EQ(ronny_header_make(ronny_header_sender(header), ronny_header_receiver(header),
                                    ronny_header_type(header)),
                  header);
        EXPECT_EQ(RONNY_HEADER(byte >> 6, (byte >> 4) & 3u, byte & 15u), header);
    }
}

struct TableRow {
    ronny_msg_id id;
    const char *ident;
    uint8_t header;
    uint8_t length;
    ronny_module from;
    ronny_module to;
};

#define ROW(ident, fn, header, name, from, to, payload, cast) \
    {RONNY_MSG_##ident, #ident, RONNY_HDR_##ident, RONNY_LEN_##ident, RONNY_MODULE_##from,         \
     RONNY_MODULE_##to},
const TableRow kRows[] = {RONNY_MESSAGES_ALL(ROW)};
#undef ROW

// The FROM/TO columns of each entry agree with its header bits, and the
// run-time table (ronny_info) agrees with the compile-time constants.
TEST(HeaderBits, AgreeWithEveryTableEntry)
{
    for (const TableRow &row : kRows) {
        SCOPED_TRACE(row.ident);
        EXPECT_EQ(ronny_header_sender(row.header), row.from);
        EXPECT_EQ(ronny_header_receiver(row.header), row.to);
        EXPECT_EQ(ronny_header_make(row.from, row.to, ronny_header_type(row.header)), row.header);
        const ronny_message_info *info = ronny_info(row.id);
        ASSERT_NE(info, nullptr);
        EXPECT_EQ(info->header, row.header);
        EXPECT_EQ(info->length, row.length);
        EXPECT_EQ(info->from, row.from);
        EXPECT_EQ(info->to, row.to);
        EXPECT_GE(row.length, 1);
        EXPECT_LE(row.length, RONNY_MAX_FRAME);
    }
}

// The path a message travels is what its bits say, except for the 2015
// sound command: its bits read PC -> sensor, but it goes control -> comm.
TEST(Route, FollowsTheBitsExceptForTheSoundCommand)
{
    for (const TableRow &row : kRows) {
        SCOPED_TRACE(row.ident);
        ronny_module sender = RONNY_MODULE_PC, receiver = RONNY_MODULE_PC;
        ASSERT_EQ(ronny_route(row.id, &sender, &receiver), 1);
        if (row.id == RONNY_MSG_PLAY_SOUND) {
            EXPECT_EQ(sender, RONNY_MODULE_CONTROL);
            EXPECT_EQ(receiver, RONNY_MODULE_COMM);
        } else {
            EXPECT_EQ(sender, row.from);
            EXPECT_EQ(receiver, row.to);
        }
    }
    ronny_module sender = RONNY_MODULE_SENSOR, receiver = RONNY_MODULE_SENSOR;
    EXPECT_EQ(ronny_route(RONNY_MSG_COUNT, &sender, &receiver), 0);
    EXPECT_EQ(sender, RONNY_MODULE_SENSOR);
    EXPECT_EQ(receiver, RONNY_MODULE_SENSOR);
}

TEST(Table, InfoIsNullOutOfRange)
{
    EXPECT_EQ(ronny_info(RONNY_MSG_COUNT), nullptr);
    EXPECT_EQ(std::string(ronny_message_name(RONNY_MSG_COUNT)), "?");
}

// The name table is the JSON "type" column of the table.
TEST(Table, NamesFollowTheNameColumn)
{
#define CHECK_NAME(ident, fn, header, name, from, to, payload, cast) \
    EXPECT_EQ(std::string(ronny_message_name(RONNY_MSG_##ident)), name);
    RONNY_MESSAGES_ALL(CHECK_NAME)
#undef CHECK_NAME
}

} // namespace
