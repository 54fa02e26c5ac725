#include "tests/firmware/avr/avr_image.hpp"

#include <cstdio>
#include <regex>
#include <stdexcept>

namespace ronny::firmware::test {
namespace {

// The ATmega1284P's RAM starts at 0x100; avr-gcc puts data addresses at
// 0x800000 upwards to tell them from flash addresses.
constexpr uint32_t kRamStart = 0x800100;

std::string output(const std::string &command)
{
    FILE *pipe = popen((command + " 2>&1").c_str(), "r");
    if (!pipe)
        throw std::runtime_error("cannot run " + command);
    std::string text;
    char buffer[4096];
    for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;)
        text.append(buffer, n);
    if (pclose(pipe) != 0)
        throw std::runtime_error(command + " failed:\n" + text);
    return text;
}

uint32_t symbolValue(const std::string &table, const std::string &name)
{
    const std::regex row("(^|\n)([0-9a-f]+) [^\n]*\t[0-9a-f]+ " + name + "\n");
    std::smatch m;
    if (!std::regex_search(table, m, row))
        throw std::runtime_error("no symbol " + name);
    return static_cast<uint32_t>(std::stoul(m[2], nullptr, 16));
}

} // namespace

AvrImage readAvrImage(const std::string &objdump, const std::string &elf)
{
    const std::string quoted = "'" + elf + "'";
    const std::string symbols = output(objdump + " -t " + quoted);
    AvrImage image;
    image.graph = CallGraph::parse(symbols, output(objdump + " -d " + quoted),
                                   output(objdump + " -r " + quoted));
    image.staticRamBytes = symbolValue(symbols, "__bss_end") - kRamStart;
    return image;
}

} // namespace ronny::firmware::test
