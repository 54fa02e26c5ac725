// Runs the real `ronny` binary: decode of a file and of stdin with the exact
// JSON lines docs/protocol.md describes, the summary on stderr, exit statuses, the 2015
// dialect, encode back to identical bytes, and encode's errors naming the line.
#include <gtest/gtest.h>

#include <unistd.h>

#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "protocol/ronny_protocol.h"
#include "tests/cli/ronny_command.hpp"
#include "tests/support/process_runner.hpp"

namespace {

using ronny::test::ProcessResult;
using ronny::test::readFile;
using ronny::test::runProcess;
using ronny::test::writeFile;

using ronny::test::kRonny;
const std::string kWorkDir = RONNY_CLI_WORK_DIR;
const std::string kSamples = RONNY_SAMPLES_DIR;

// A file in the work directory, unique to this test and process.
std::string workFile(const std::string &suffix)
{
    const auto *test = ::testing::UnitTest::GetInstance()->current_test_info();
    return kWorkDir + "/" + test->test_suite_name() + "." + test->name() + "-" +
           std::to_string(getpid()) + suffix;
}

ProcessResult ronny(const std::vector<std::string> &args, const std::string &stdinPath = "/dev/null")
{
    std::vector<std::string> argv = {kRonny};
    argv.insert(argv.end(), args.begin(), args.end());
    return runProcess(argv, stdinPath);
}

std::vector<std::string> lines(const std::string &text)
{
    std::vector<std::string> result;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        result.push_back(line);
    return result;
}

template <typename Pack> void append(std::string &stream, Pack pack)
{
    uint8_t frame[RONNY_MAX_FRAME];
    const size_t length = pack(frame, sizeof frame);
    ASSERT_GT(length, 0u);
    stream.append(reinterpret_cast<const char *>(frame), length);
}

// position, an unknown byte, a sensor relay, a position whose x (0x34) is
// out of range and is itself mapped_wall's header, a trim, tape found, and
// set_kp cut off at the end.
std::string standardStream()
{
    std::string s;
    append(s, [](uint8_t *b, size_t c) { return ronny_pack_position(b, c, 3, 29); });
    s += '\x7f';
    const uint16_t mm[RONNY_IR_COUNT] = {71, 304, 148, 1000, 4660};
    append(s, [&](uint8_t *b, size_t c) { return ronny_pack_sensor_relay(b, c, mm); });
    s += char(RONNY_HDR_POSITION);
    append(s, [](uint8_t *b, size_t c) { return ronny_pack_mapped_wall(b, c, 3, 4); });
    append(s, [](uint8_t *b, size_t c) { return ronny_pack_set_motor_trim(b, c, -5); });
    append(s, [](uint8_t *b, size_t c) { return ronny_pack_tape_found(b, c); });
    s += char(RONNY_HDR_SET_KP);
    return s;
}

const std::vector<std::string> kStandardLines = {
    R"({"offset":0,"header":"0x30","type":"position","from":"control","to":"pc","x":3,"y":29})",
    R"({"type":"error","kind":"unknown_header","offset":3,"byte":"0x7f"})",
    R"({"offset":4,"header":"0xb0","type":"sensor_relay","from":"comm","to":"pc","left_rear":71,"left_front":304,"right_front":148,"right_rear":1000,"front":4660})",
    R"({"type":"error","kind":"invalid_payload","offset":15,"byte":"0x30"})",
    R"({"offset":16,"header":"0x34","type":"mapped_wall","from":"control","to":"pc","x":3,"y":4})",
    R"({"offset":19,"header":"0xc9","type":"set_motor_trim","from":"pc","to":"control","value":-5})",
    R"({"offset":21,"header":"0x42","type":"tape_found","from":"sensor","to":"control"})",
    R"({"type":"error","kind":"truncated","offset":22,"byte":"0xc7"})",
};

// The summary names bytes, messages and each error kind with its count.
void expectSummary(const std::string &err, unsigned bytes, unsigned messages, unsigned unknown,
                   unsigned invalid, unsigned truncated)
{
    EXPECT_TRUE(std::regex_search(err, std::regex("\\b" + std::to_string(bytes) + " bytes")))
        << err;
    EXPECT_TRUE(std::regex_search(err, std::regex("\\b" + std::to_string(messages) + " messages")))
        << err;
    EXPECT_TRUE(std::regex_search(err, std::regex("\\b" + std::to_string(unknown) + " unknown_header")))
        << err;
    EXPECT_TRUE(std::regex_search(err, std::regex("\\b" + std::to_string(invalid) + " invalid_payload")))
        << err;
    EXPECT_TRUE(std::regex_search(err, std::regex("\\b" + std::to_string(truncated) + " truncated")))
        << err;
}

TEST(CliDecode, FilePrintsExactJsonLinesAndASummary)
{
    const std::string input = workFile(".bin");
    writeFile(input, standardStream());
    const ProcessResult result = ronny({"decode", input});
    EXPECT_EQ(result.exitStatus, 0) << "errors in the stream still exit 0";
    EXPECT_EQ(lines(result.out), kStandardLines);
    EXPECT_EQ(result.out.back(), '\n');
    expectSummary(result.err, 23, 5, 1, 1, 1);
}

TEST(CliDecode, StdinGivesTheSameOutput)
{
    const std::string input = workFile(".bin");
    writeFile(input, standardStream());
    const ProcessResult result = ronny({"decode", "-"}, input);
    EXPECT_EQ(result.exitStatus, 0);
    EXPECT_EQ(lines(result.out), kStandardLines);
    expectSummary(result.err, 23, 5, 1, 1, 1);
}

TEST(CliDecode, EmptyInput)
{
    const ProcessResult result = ronny({"decode", "-"});
    EXPECT_EQ(result.exitStatus, 0);
    EXPECT_EQ(result.out, "");
    expectSummary(result.err, 0, 0, 0, 0, 0);
}

TEST(CliDecode, Dialect2015)
{
    std::string s;
    const uint16_t mm[RONNY_IR_COUNT] = {140, 141, 142, 143, 891};
    append(s, [&](uint8_t *b, size_t c) { return ronny_pack_sensor_readings(b, c, mm); });
    append(s, [](uint8_t *b, size_t c) { return ronny_pack_odometry_2015(b, c, 100); });
    append(s, [](uint8_t *b, size_t c) { return ronny_pack_comm_error_report(b, c, 0xD1); });
    const std::string input = workFile(".bin");
    writeFile(input, s);

    const ProcessResult old = ronny({"decode", "--dialect", "2015", input});
    EXPECT_EQ(old.exitStatus, 0);
    EXPECT_EQ(lines(old.out),
              std::vector<std::string>({
                  R"({"offset":0,"header":"0x40","type":"sensor_readings","from":"sensor","to":"control","left_rear":140,"left_front":141,"right_front":142,"right_rear":143,"front":891})",
                  R"({"offset":11,"header":"0x41","type":"odometry","from":"sensor","to":"control","distance_mm":100})",
                  R"({"offset":13,"header":"0x46","type":"comm_error_report","from":"sensor","to":"control","bus_header":"0xd1"})",
              }));
    expectSummary(old.err, 17, 3, 0, 0, 0);

    // The standard dialect reads 0x41 with two data bytes (the 'F' becomes
    // the rotation), does not know 'E' (0x45) and 'L' (0x4c), and finds the
    // sound command 0xd1 cut off by the end of the input.
    const ProcessResult standard = ronny({"decode", input});
    EXPECT_EQ(standard.exitStatus, 0);
    EXPECT_EQ(lines(standard.out),
              std::vector<std::string>({
                  R"({"offset":0,"header":"0x40","type":"sensor_readings","from":"sensor","to":"control","left_rear":140,"left_front":141,"right_front":142,"right_rear":143,"front":891})",
                  R"({"offset":11,"header":"0x41","type":"odometry","from":"sensor","to":"control","distance_mm":100,"rotation_deg":70})",
                  R"({"type":"error","kind":"unknown_header","offset":14,"byte":"0x45"})",
                  R"({"type":"error","kind":"unknown_header","offset":15,"byte":"0x4c"})",
                  R"({"type":"error","kind":"truncated","offset":16,"byte":"0xd1"})",
              }));
}

TEST(CliDecode, UnreadableFileFailsWithAMessage)
{
    const std::string missing = workFile(".does-not-exist");
    const ProcessResult result = ronny({"decode", missing});
    EXPECT_NE(result.exitStatus, 0);
    EXPECT_EQ(result.out, "");
    EXPECT_NE(result.err.find(missing), std::string::npos) << result.err;
}

TEST(CliDecode, BadArgumentsFail)
{
    EXPECT_NE(ronny({"decode"}).exitStatus, 0);
    const ProcessResult dialect = ronny({"decode", "--dialect", "1999", "-"});
    EXPECT_NE(dialect.exitStatus, 0);
    EXPECT_NE(dialect.err.find("1999"), std::string::npos) << dialect.err;
    EXPECT_NE(ronny({"no-such-command"}).exitStatus, 0);
}

TEST(CliEncode, JsonLinesToIdenticalBytes)
{
    std::string expected;
    append(expected, [](uint8_t *b, size_t c) { return ronny_pack_autonomous_mode(b, c); });
    append(expected, [](uint8_t *b, size_t c) { return ronny_pack_mapped_goal(b, c, 17, 5); });
    append(expected, [](uint8_t *b, size_t c) { return ronny_pack_set_kp(b, c, 100); });
    append(expected, [](uint8_t *b, size_t c) { return ronny_pack_odometry(b, c, -3, 20); });
    const std::string input = workFile(".jsonl");
    writeFile(input, "{\"type\":\"autonomous_mode\"}\n"
                     "\n" // blank lines are allowed
                     "{\"offset\":7,\"type\":\"mapped_goal\",\"x\":17,\"y\":5}\n"
                     "{\"type\":\"set_kp\",\"value\":100}\n"
                     "{\"type\":\"odometry\",\"distance_mm\":-3,\"rotation_deg\":20}\n");
    const ProcessResult fromFile = ronny({"encode", input});
    EXPECT_EQ(fromFile.exitStatus, 0) << fromFile.err;
    EXPECT_EQ(fromFile.out, expected);
    const ProcessResult fromStdin = ronny({"encode", "-"}, input);
    EXPECT_EQ(fromStdin.exitStatus, 0) << fromStdin.err;
    EXPECT_EQ(fromStdin.out, expected);
}

// decode's output, fed to encode, gives the original bytes back.
TEST(CliEncode, DecodeOutputEncodesToTheSameBytes)
{
    std::string stream;
    for (uint8_t step = 0; step < 30; ++step) {
        const uint16_t mm[RONNY_IR_COUNT] = {uint16_t(100 + step), 120, 130, 140, uint16_t(step * 1000)};
        append(stream, [&](uint8_t *b, size_t c) { return ronny_pack_sensor_relay(b, c, mm); });
        append(stream, [&](uint8_t *b, size_t c) {
            return ronny_pack_odometry(b, c, int8_t(step - 15), int8_t(-step));
        });
        append(stream, [&](uint8_t *b, size_t c) { return ronny_pack_position(b, c, step, 32 - step); });
    }
    const std::string binary = workFile(".bin");
    const std::string decoded = workFile(".jsonl");
    writeFile(binary, stream);
    const ProcessResult decode = ronny({"decode", binary});
    ASSERT_EQ(decode.exitStatus, 0);
    EXPECT_EQ(lines(decode.out).size(), 90u);
    writeFile(decoded, decode.out);
    const ProcessResult encode = ronny({"encode", decoded});
    EXPECT_EQ(encode.exitStatus, 0) << encode.err;
    EXPECT_EQ(encode.out, stream);
}

// Larger than any read buffer, with 11-byte frames straddling every chunk
// boundary a reader might use: from a file and from a pipe-like stdin.
TEST(CliDecode, LongStreamDecodesCompletelyAndEncodesBack)
{
    std::string stream;
    for (unsigned i = 0; i < 8000; ++i) { // 88 kB: more than a 64 KiB buffer
        const uint16_t mm[RONNY_IR_COUNT] = {uint16_t(i), uint16_t(i * 7), 0, 65535, 500};
        append(stream, [&](uint8_t *b, size_t c) { return ronny_pack_sensor_relay(b, c, mm); });
        if (i % 1000 == 999)
            stream += '\xff';
    }
    const std::string binary = workFile(".bin");
    writeFile(binary, stream);
    for (const ProcessResult &decode : {ronny({"decode", binary}), ronny({"decode", "-"}, binary)}) {
        ASSERT_EQ(decode.exitStatus, 0);
        EXPECT_EQ(lines(decode.out).size(), 8008u);
        expectSummary(decode.err, unsigned(stream.size()), 8000, 8, 0, 0);
        const std::string decoded = workFile(".jsonl");
        writeFile(decoded, decode.out);
        const ProcessResult encode = ronny({"encode", decoded});
        ASSERT_EQ(encode.exitStatus, 0) << encode.err;
        EXPECT_TRUE(encode.out == stream) << "decode | encode changed the stream";
    }
}

// A bad third line: non-zero exit and an error that names line 3.
void expectEncodeRejectsLine3(const std::string &badLine, const std::string &mentioned)
{
    SCOPED_TRACE(badLine);
    const std::string input = workFile(".jsonl");
    writeFile(input, "{\"type\":\"drive_forward\"}\n{\"type\":\"turn_left\"}\n" + badLine +
                         "\n{\"type\":\"drive_backward\"}\n");
    const ProcessResult result = ronny({"encode", input});
    EXPECT_NE(result.exitStatus, 0);
    EXPECT_TRUE(std::regex_search(result.err, std::regex("(line |:)3\\b"))) << result.err;
    EXPECT_NE(result.err.find(mentioned), std::string::npos) << result.err;
}

TEST(CliEncode, UnknownTypeNamesTheLine)
{
    expectEncodeRejectsLine3(R"({"type":"fly"})", "fly");
}

TEST(CliEncode, MissingFieldNamesTheLine)
{
    expectEncodeRejectsLine3(R"({"type":"position","x":4})", "y");
}

TEST(CliEncode, Coordinate33NamesTheLine)
{
    expectEncodeRejectsLine3(R"({"type":"mapped_wall","x":33,"y":1})", "x");
}

TEST(CliEncode, MalformedJsonNamesTheLine)
{
    expectEncodeRejectsLine3(R"({"type":"position","x":4,)", "JSON");
}

TEST(CliEncode, UnreadableFileFails)
{
    const std::string missing = workFile(".does-not-exist");
    const ProcessResult result = ronny({"encode", missing});
    EXPECT_NE(result.exitStatus, 0);
    EXPECT_NE(result.err.find(missing), std::string::npos) << result.err;
}

TEST(CliEncode, Dialect2015)
{
    const std::string input = workFile(".jsonl");
    writeFile(input, "{\"type\":\"odometry\",\"distance_mm\":100}\n"
                     "{\"type\":\"comm_error_report\",\"bus_header\":\"0xd1\"}\n");
    const ProcessResult old = ronny({"encode", "--dialect", "2015", input});
    EXPECT_EQ(old.exitStatus, 0) << old.err;
    std::string expected;
    append(expected, [](uint8_t *b, size_t c) { return ronny_pack_odometry_2015(b, c, 100); });
    append(expected, [](uint8_t *b, size_t c) { return ronny_pack_comm_error_report(b, c, 0xD1); });
    EXPECT_EQ(old.out, expected);
    // Without the dialect, odometry lacks rotation_deg (line 1) and the
    // error report does not exist (line 2).
    const ProcessResult standard = ronny({"encode", input});
    EXPECT_NE(standard.exitStatus, 0);
    EXPECT_TRUE(std::regex_search(standard.err, std::regex("(line |:)1\\b"))) << standard.err;
    EXPECT_TRUE(std::regex_search(standard.err, std::regex("(line |:)2\\b"))) << standard.err;
}

} // namespace
