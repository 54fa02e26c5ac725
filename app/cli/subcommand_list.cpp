#include "cli/subcommand.hpp"

namespace ronny::cli {

int runDecode(const std::vector<std::string> &args);
int runEncode(const std::vector<std::string> &args);
int runExport(const std::vector<std::string> &args);
int runReplay(const std::vector<std::string> &args);
int runMaze(const std::vector<std::string> &args);
int runSim(const std::vector<std::string> &args);
int runMission(const std::vector<std::string> &args);
int runEmu(const std::vector<std::string> &args);
int runReport(const std::vector<std::string> &args);
int runCalibration(const std::vector<std::string> &args);

const std::vector<Subcommand> &subcommands()
{
    static const std::vector<Subcommand> list = {
        {"decode", "decode [--dialect 2015] FILE|-",
         "decode a byte stream into JSON lines (messages and errors)", runDecode},
        {"encode", "encode [--dialect 2015] FILE|-",
         "encode JSON lines (as decode prints them) into bytes on stdout", runEncode},
        {"export", "export FILE|- --csv [--dialect standard|2015]",
         "a recording's sensor readings as CSV (time, five distances, distance driven)",
         runExport},
        {"report", "report FILE|- [--json] [--png OUT] [--pdf OUT] [--manual-corrections N] [--package-outside-cm CM]",
         "a recording's mission report: phases, mapping/rescue/total time by the rules, the run; as a page (PNG, PDF)",
         runReport},
        {"replay", "replay FILE --pty [--speed X]",
         "play a recording's robot side into a new pseudo-terminal (path on stdout)", runReplay},
        {"maze", "maze check FILE | maze generate --seed N [--size 15] [--loops K] [--fill 0.5]",
         "check a maze file against the track rules, or write a random valid maze", runMaze},
        {"sim", "sim --maze FILE [--seed N] [--mode autonomous|manual] --pty",
         "run the simulated robot in real time behind a new pseudo-terminal (path on stdout)", runSim},
        {"mission", "mission --maze FILE [--seed N] [--json] [--record FILE [--force]] [--emulated]",
         "run a whole autonomous mission headless and score it (exit 0 only on full success)",
         runMission},
        {"emu", "emu --maze FILE [--seed N] [--mode autonomous|manual] --pty",
         "the real firmware images on emulated chips behind a new pseudo-terminal (needs ronny-emu)", runEmu},
        {"calibration", "calibration --port PATH [--baud N] [--save FILE | --write FILE]",
         "read a robot's calibration (print it, or save a file), or write a file to it with a read-back",
         runCalibration},
    };
    return list;
}

} // namespace ronny::cli
