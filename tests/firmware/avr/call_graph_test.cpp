// The AVR images have no recursion: their call graphs, read from the
// disassembly, have no cycle, so the stack of each is bounded, and the
// bound fits the chip's RAM next to the image's static data. A test image
// with recursion shows the check finds it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>

#include "tests/firmware/avr/avr_image.hpp"

using ronny::firmware::test::AvrImage;
using ronny::firmware::test::CallGraph;
using ronny::firmware::test::readAvrImage;

namespace {

// ATmega1284P: 16 KiB of RAM, shared by .data, .bss and the stack.
constexpr uint32_t kChipRamBytes = 16384;

// Read once per unit: parsing a disassembly takes a while in this build.
const AvrImage &image(const std::string &unit)
{
    static std::map<std::string, AvrImage> images;
    auto found = images.find(unit);
    if (found == images.end())
        found = images.emplace(unit, readAvrImage(RONNY_AVR_OBJDUMP, std::string(RONNY_AVR_IMAGE_DIR) + "/ronny_" +
                                                                          unit + ".elf"))
                    .first;
    return found->second;
}

std::string join(const std::vector<std::string> &names, const char *separator)
{
    std::string text;
    for (const std::string &name : names)
        text += (text.empty() ? "" : separator) + name;
    return text;
}

std::string describe(const std::vector<std::vector<std::string>> &cycles)
{
    std::string text;
    for (const auto &cycle : cycles)
        text += "\n  cycle: " + join(cycle, ", ");
    return text;
}

size_t function(const CallGraph &graph, const std::string &name)
{
    const auto index = graph.find(name);
    if (!index)
        throw std::runtime_error(name + " is not in the image");
    return *index;
}

// Worst stack of main and of the deepest interrupt (interrupts do not nest:
// the images never re-enable them inside a handler).
void expectStackFits(const std::string &unit, const AvrImage &image)
{
    const CallGraph &graph = image.graph;
    const size_t main = function(graph, "main");
    const uint32_t mainBytes = 2 + graph.worstStack(main); // main is called by the start-up code
    uint32_t interruptBytes = 0;
    std::string deepestInterrupt = "none";
    for (size_t i = 0; i < graph.functions().size(); ++i) {
        if (graph.functions()[i].name.rfind("__vector_", 0) != 0)
            continue;
        const uint32_t bytes = 2 + graph.worstStack(i); // the return address the interrupt pushes
        if (bytes > interruptBytes) {
            interruptBytes = bytes;
            deepestInterrupt = graph.functions()[i].name;
        }
    }
    std::printf("%s: static RAM %u B, stack at most %u B (main %u: %s; interrupt %u: %s), %u B to spare\n",
                unit.c_str(), image.staticRamBytes, mainBytes + interruptBytes, mainBytes,
                join(graph.deepestPath(main), " > ").c_str(), interruptBytes, deepestInterrupt.c_str(),
                kChipRamBytes - image.staticRamBytes - mainBytes - interruptBytes);
    EXPECT_LE(image.staticRamBytes + mainBytes + interruptBytes, kChipRamBytes) << unit;
}

class Image : public ::testing::TestWithParam<std::string> {};

TEST_P(Image, HasNoRecursion)
{
    const AvrImage &avr = image(GetParam());
    const auto cycles = avr.graph.cycles();
    EXPECT_TRUE(cycles.empty()) << GetParam() << " calls itself:" << describe(cycles);
    // Indirect calls are followed: the image's function pointers were found.
    for (const auto &f : avr.graph.functions()) {
        if (f.indirect) {
            EXPECT_FALSE(avr.graph.addressTaken().empty()) << f.name << " calls through a pointer to nothing known";
        }
    }
}

TEST_P(Image, StackFitsTheChip)
{
    const AvrImage &avr = image(GetParam());
    ASSERT_TRUE(avr.graph.cycles().empty());
    expectStackFits(GetParam(), avr);
}

INSTANTIATE_TEST_SUITE_P(Unit, Image, ::testing::Values("control", "sensor", "comm"),
                         [](const ::testing::TestParamInfo<std::string> &info) { return info.param; });

TEST(ControlImage, MainReachesEveryMissionState)
{
    // The check sees the mission: main reaches the dispatcher, and the
    // dispatcher every state's handlers.
    const CallGraph &graph = image("control").graph;
    const size_t main = function(graph, "main");
    const size_t tick = function(graph, "control_mission_tick");
    EXPECT_TRUE(graph.reaches(main, tick));
    for (const char *handler : {"control_enter_maze_tick", "control_search_enter", "control_search_tick",
                                "control_navigate_enter", "control_navigate_tick", "control_return_enter",
                                "control_return_tick", "control_grab_package_enter", "control_grab_package_tick",
                                "control_drop_package_enter", "control_drop_package_tick", "control_end_enter",
                                "control_end_tick"})
        EXPECT_TRUE(graph.reaches(tick, function(graph, handler))) << handler;
}

TEST(ControlImage, IndirectCallsReachTheHardwareLayer)
{
    // The outputs the core calls through control_io.
    const auto taken = image("control").graph.addressTaken();
    for (const char *output : {"control_hardware_set_motors", "control_hardware_set_claw",
                               "control_hardware_set_leds", "twi_send"})
        EXPECT_NE(std::find(taken.begin(), taken.end(), output), taken.end()) << output;
}

// Two functions in avr-objdump's formats: `dispatch` jumps through a
// pointer (ijmp), `helper` calls dispatch. Whether the pair is a cycle
// depends only on whether the image takes helper's address.
const char *kSymbols = "00000100 g     F .text\t00000004 dispatch\n"
                       "00000104 g     F .text\t00000004 helper\n";
const char *kDisassembly = "     100:\t09 94       \tijmp\n"
                           "     102:\t08 95       \tret\n"
                           "     104:\t0e 94 80 00 \tcall\t0x100\t; 0x100 <dispatch>\n"
                           "     108:\t08 95       \tret\n";

CallGraph graphWith(const std::string &relocations)
{
    return CallGraph::parse(kSymbols, kDisassembly, "RELOCATION RECORDS FOR [.data]:\nOFFSET   TYPE              VALUE \n" +
                                                         relocations);
}

TEST(CallGraph, AStoredCodeAddressIsAFunctionPointer)
{
    EXPECT_EQ(graphWith("00000002 R_AVR_16_PM       helper\n").cycles().size(), 1u);
    EXPECT_EQ(graphWith("00000002 R_AVR_16_PM       .text+0x00000104\n").cycles().size(), 1u);
    EXPECT_EQ(graphWith("000001cc R_AVR_LO8_LDI_GS  helper\n000001ce R_AVR_HI8_LDI_GS  helper\n").cycles().size(),
              1u);
}

TEST(CallGraph, ANumberEqualToAnAddressIsNot)
{
    // helper's word address is 0x82: a data pointer to it, a table jump's
    // base, or a pointer into its middle take no function's address.
    for (const char *record : {"00000002 R_AVR_16          .data+0x00000082\n",
                               "00001130 R_AVR_LO8_LDI_PM_NEG  .text+0x00000104\n",
                               "00000002 R_AVR_16_PM       .text+0x00000106\n"}) {
        const CallGraph graph = graphWith(record);
        EXPECT_TRUE(graph.cycles().empty()) << record;
        EXPECT_TRUE(graph.addressTaken().empty()) << record;
    }
}

TEST(CallGraph, AnImageWithoutRelocationsIsRefused)
{
    EXPECT_THROW(CallGraph::parse(kSymbols, kDisassembly, ""), std::runtime_error);
}

TEST(RecursiveImage, BothCyclesAreFound)
{
    const CallGraph graph = readAvrImage(RONNY_AVR_OBJDUMP, RONNY_AVR_RECURSIVE_IMAGE).graph;
    const auto cycles = graph.cycles();
    ASSERT_EQ(cycles.size(), 2u) << describe(cycles);
    const std::string text = describe(cycles);
    for (const char *name : {"enter@", "search_enter@", "search_tick@", "report@", "on_report@"})
        EXPECT_NE(text.find(std::string(" ") + name), std::string::npos) << name << text;
    EXPECT_THROW(graph.worstStack(function(graph, "main")), std::logic_error);
}

} // namespace
