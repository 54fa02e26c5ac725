// `ronny report` of a recording of `ronny mission --emulated --record`
// against that mission's own score: the same completed flag, mapping,
// rescue and total time within 0.1 s, with the phases the control unit
// reported.
#ifndef RONNY_TESTS_EMU_REPORT_AGREEMENT_HPP
#define RONNY_TESTS_EMU_REPORT_AGREEMENT_HPP

#include <string>

#include <nlohmann/json.hpp>

namespace ronny::emu::test {

// The last line of a program's output as JSON.
nlohmann::json lastJsonLine(const std::string &out);

// Runs `ronny report RECORD --json` and compares it with the mission's JSON.
void expectReportAgrees(const std::string &record, const nlohmann::json &mission, const std::string &name);

} // namespace ronny::emu::test

#endif
