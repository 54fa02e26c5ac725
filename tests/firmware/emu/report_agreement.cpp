#include "tests/firmware/emu/report_agreement.hpp"

#include <gtest/gtest.h>

#include "tests/support/process_runner.hpp"

namespace ronny::emu::test {

nlohmann::json lastJsonLine(const std::string &out)
{
    const size_t end = out.find_last_not_of('\n');
    const size_t begin = out.find_last_of('\n', end);
    return nlohmann::json::parse(out.substr(begin == std::string::npos ? 0 : begin + 1, end + 1));
}

void expectReportAgrees(const std::string &record, const nlohmann::json &m, const std::string &name)
{
    const auto report = ronny::test::runProcess({RONNY_CLI_PROGRAM, "report", record, "--json"});
    ASSERT_EQ(report.exitStatus, 0) << name << ": " << report.err;
    const nlohmann::json r = lastJsonLine(report.out);
    EXPECT_EQ(r["completed"], m["completed"]) << name;
    for (const char *key : {"mapping_time_s", "rescue_time_s", "total_time_s"}) {
        ASSERT_TRUE(r[key].is_number()) << name << " " << key << "\n" << r.dump();
        EXPECT_NEAR(r[key].get<double>(), m[key].get<double>(), 0.1) << name << " " << key;
    }
    EXPECT_EQ(r["phase_source"], "reported") << name;
    EXPECT_EQ(r["link"], "emulator") << name;
    EXPECT_EQ(r["package_in_goal"], m["package_in_goal"]) << name;
    EXPECT_EQ(r["decoder_errors"], 0) << name;
}

} // namespace ronny::emu::test
