// Loading the firmware images: the project's images load with their
// device and symbols; anything else is refused with a message that names
// the file and says what is wrong, by the library and by both programs.
#include <gtest/gtest.h>

#include "emu/elf_image.hpp"
#include "tests/firmware/emu/emu_test_support.hpp"
#include "tests/support/process_runner.hpp"

namespace ronny::emu::test {
namespace {

ImageError refusal(const std::string &path)
{
    try {
        loadElfImage(path, mega::kDeviceName);
    } catch (const ImageError &error) {
        return error;
    }
    ADD_FAILURE() << path << " was accepted";
    return ImageError("");
}

TEST(Images, TheProjectsImagesLoadForTheAtmega1284p)
{
    for (Unit unit : kUnits) {
        const ElfImage image = loadElfImage(projectImage(unit), mega::kDeviceName);
        EXPECT_EQ(image.device, "atmega1284p");
        EXPECT_GT(image.codeEnd, 0x100u);
        EXPECT_EQ(image.flash.size(), image.codeEnd);
        EXPECT_TRUE(image.symbol("main").has_value()) << unitName(unit);
        // .data and .bss end somewhere in the 16 KiB of RAM.
        EXPECT_GT(image.dataEnd(), mega::kRamStart);
        EXPECT_LT(image.dataEnd(), mega::kRamEnd);
    }
}

TEST(Images, AMissingImageIsRefusedByName)
{
    const std::string path = testImage("no_such_image.elf");
    const std::string message = refusal(path).what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find("cannot open"), std::string::npos) << message;
}

TEST(Images, AHexFileIsNotAnElf)
{
    const std::string path = std::string(RONNY_EMU_IMAGE_DIR) + "/ronny_control.hex";
    const std::string message = refusal(path).what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find("not an ELF"), std::string::npos) << message;
}

TEST(Images, AnImageForAnotherMcuIsRefused)
{
    const std::string path = testImage("idle_atmega328p.elf");
    const std::string message = refusal(path).what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find("atmega328p"), std::string::npos) << message;
    EXPECT_NE(message.find("atmega1284p"), std::string::npos) << message;
}

TEST(Images, AnElfForAnotherProcessorIsRefused)
{
    const std::string path = RONNY_EMU_PROGRAM; // an x86-64 program
    const std::string message = refusal(path).what();
    EXPECT_NE(message.find("not an AVR image"), std::string::npos) << message;
}

TEST(Images, TheRobotChecksEveryImageBeforeRunning)
{
    EmulatorImages images = projectImages();
    images.comm = testImage("idle_atmega328p.elf");
    try {
        EmulatedRobot robot(loadTestMaze("01-straight.txt"), images);
        FAIL() << "the robot started with a wrong image";
    } catch (const ImageError &error) {
        EXPECT_NE(std::string(error.what()).find("idle_atmega328p.elf"), std::string::npos) << error.what();
    }
}

TEST(Images, BothProgramsNameTheBadImageAndExitWithTwo)
{
    const std::string wrong = testImage("idle_atmega328p.elf");
    const auto mission = ronny::test::runProcess(
        {RONNY_CLI_PROGRAM, "mission", "--emulated", "--maze", bundledMaze("01-straight.txt"), "--sensor", wrong});
    EXPECT_EQ(mission.exitStatus, 2);
    EXPECT_NE(mission.err.find(wrong), std::string::npos) << mission.err;
    const auto serve = ronny::test::runProcess({RONNY_EMU_PROGRAM, "serve", "--maze", bundledMaze("01-straight.txt"),
                                               "--pty", "--images", testImage("missing")});
    EXPECT_EQ(serve.exitStatus, 2);
    EXPECT_NE(serve.err.find(testImage("missing") + "/ronny_control.elf"), std::string::npos) << serve.err;
    EXPECT_TRUE(serve.out.empty()) << "no pseudo-terminal is opened for a robot that cannot run";
}

} // namespace
} // namespace ronny::emu::test
