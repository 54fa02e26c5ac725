// The bundled sample streams (resources/samples) decode without trouble,
// show their corruption as errors, and `decode | encode` gives back exactly
// the recorded bytes (the error lines carry the skipped bytes).
#include <gtest/gtest.h>

#include <unistd.h>

#include <sstream>

#include <nlohmann/json.hpp>

#include "tests/support/process_runner.hpp"

namespace {

using ronny::test::ProcessResult;
using ronny::test::readFile;
using ronny::test::runProcess;
using ronny::test::writeFile;

struct Sample {
    const char *file;
    const char *dialect;
};

// Names the sample in test output (and in ctest's test names).
void PrintTo(const Sample &sample, std::ostream *out) { *out << sample.file; }

class SampleStream : public ::testing::TestWithParam<Sample> {
protected:
    std::string path() const { return std::string(RONNY_SAMPLES_DIR) + "/" + GetParam().file; }
    ProcessResult ronny(const std::string &command, const std::string &file) const
    {
        return runProcess({RONNY_CLI_PATH, command, "--dialect", GetParam().dialect, file});
    }
};

TEST_P(SampleStream, DecodesToMessagesAndAFewErrors)
{
    const ProcessResult decode = ronny("decode", path());
    ASSERT_EQ(decode.exitStatus, 0) << decode.err;
    std::istringstream lines(decode.out);
    size_t messages = 0, errors = 0;
    for (std::string line; std::getline(lines, line);) {
        const auto object = nlohmann::json::parse(line);
        ASSERT_TRUE(object.is_object()) << line;
        if (object.at("type") == "error")
            ++errors;
        else
            ++messages;
    }
    EXPECT_GE(messages, 100u);
    EXPECT_GE(errors, 1u) << "the samples carry a few corrupt bytes";
    EXPECT_LE(errors, 10u);
}

TEST_P(SampleStream, DecodeThenEncodeGivesTheSameBytes)
{
    const ProcessResult decode = ronny("decode", path());
    ASSERT_EQ(decode.exitStatus, 0) << decode.err;
    const std::string jsonLines = std::string(RONNY_CLI_WORK_DIR) + "/sample-" +
                                  GetParam().dialect + "-" + std::to_string(getpid()) + ".jsonl";
    writeFile(jsonLines, decode.out);
    const ProcessResult encode = ronny("encode", jsonLines);
    ASSERT_EQ(encode.exitStatus, 0) << encode.err;
    EXPECT_EQ(encode.out, readFile(path()));
}

INSTANTIATE_TEST_SUITE_P(Bundled, SampleStream,
                         ::testing::Values(Sample{"robot-to-pc.bin", "standard"},
                                           Sample{"robot-to-pc-2015.bin", "2015"}),
                         [](const ::testing::TestParamInfo<Sample> &info) {
                             return std::string(info.param.dialect == std::string("2015")
                                                    ? "Dialect2015"
                                                    : "Standard");
                         });

} // namespace
