// The session list's summary of a file: the header from the start and the
// last record from the end, whatever lies between (a gigabyte of nothing, or
// damage), and the reasons of files it cannot read.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include "recording/record_encoding.hpp"
#include "recording/session_summary.hpp"
#include "tests/support/recording_files.hpp"

namespace ronny::recording {
namespace {

TEST(SessionSummary, ReadsTheHeaderAndTheLastRecordOfAHugeFileWithoutReadingIt)
{
    const std::string path = testing::scratchDirectory("summary-huge") + "/huge.ronnyrec";
    SessionHeader header;
    header.link = "serial";
    header.linkSettings = {{"port", "/dev/rfcomm0"}};
    testing::writeRecording(path, header, testing::smallSession());
    // A hole of a gigabyte (a sparse file: no disk used), then one record.
    std::vector<uint8_t> last;
    const uint8_t data[] = {0x30, 0x02, 0x03};
    encodeRecord(last, Direction::Received, 3600000000ull, data, sizeof data);
    const int fd = ::open(path.c_str(), O_WRONLY);
    ASSERT_GE(fd, 0);
    const off_t at = 1ll << 30;
    ASSERT_EQ(::pwrite(fd, last.data(), last.size(), at), static_cast<ssize_t>(last.size()));
    ::close(fd);

    const SessionSummary summary = readSessionSummary(path);
    ASSERT_TRUE(summary.header.has_value());
    EXPECT_EQ(summary.header->link, "serial");
    EXPECT_EQ(summary.header->setting("port"), "/dev/rfcomm0");
    EXPECT_EQ(summary.durationUs, 3600000000ull);
    EXPECT_EQ(summary.fileSize, static_cast<uint64_t>(at) + last.size());
    EXPECT_TRUE(summary.problem.empty()) << summary.problem;
}

TEST(SessionSummary, ACutEndAndAnUnreadableFileSayWhat)
{
    const std::string dir = testing::scratchDirectory("summary-cut");
    std::vector<uint8_t> bytes = testing::writeRecording(dir + "/cut.ronnyrec", SessionHeader{}, testing::smallSession());
    bytes.resize(bytes.size() - 3);
    testing::writeBytes(dir + "/cut.ronnyrec", bytes);
    const SessionSummary cut = readSessionSummary(dir + "/cut.ronnyrec");
    ASSERT_TRUE(cut.header.has_value());
    EXPECT_NE(cut.problem.find("file ends inside a record"), std::string::npos) << cut.problem;
    EXPECT_EQ(cut.durationUs, 300000u); // the last whole record

    const SessionSummary missing = readSessionSummary(dir + "/none.ronnyrec");
    EXPECT_FALSE(missing.header.has_value());
    EXPECT_EQ(missing.problem, "cannot open the file: No such file or directory");
}

} // namespace
} // namespace ronny::recording
