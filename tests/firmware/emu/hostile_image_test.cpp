// Images that are not what they say: a project image with its headers
// bent to point outside the file (a segment whose offset and size wrap in
// 32 bits, a note section that runs past the end, a section header table
// past the end, a segment beyond the flash), and files that are no images
// at all (/dev/zero, a pipe, a directory, a file larger than any image).
// Each is refused with a message that names the file, by the loader and by
// `ronny-emu run` (exit status 2), and nothing crashes or hangs.
#include <gtest/gtest.h>

#include <cstring>
#include <elf.h>
#include <fstream>
#include <iterator>
#include <sys/stat.h>
#include <unistd.h>

#include "emu/elf_image.hpp"
#include "tests/firmware/emu/emu_test_support.hpp"
#include "tests/support/process_runner.hpp"

namespace ronny::emu::test {
namespace {

std::vector<uint8_t> imageBytes(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

template <typename T> T fieldAt(const std::vector<uint8_t> &bytes, size_t offset)
{
    T value;
    std::memcpy(&value, bytes.data() + offset, sizeof value);
    return value;
}

template <typename T> void setField(std::vector<uint8_t> &bytes, size_t offset, T value)
{
    std::memcpy(bytes.data() + offset, &value, sizeof value);
}

// The sensor unit's image, bent by `bend`, written to the work folder.
template <typename Bend> std::string bentSensorImage(const std::string &name, Bend bend)
{
    std::vector<uint8_t> bytes = imageBytes(projectImage(Unit::Sensor));
    EXPECT_GT(bytes.size(), sizeof(Elf32_Ehdr));
    bend(bytes, fieldAt<Elf32_Ehdr>(bytes, 0));
    const std::string path = workPath(name);
    std::ofstream(path, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char *>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    return path;
}

size_t noteSectionHeader(const std::vector<uint8_t> &bytes, const Elf32_Ehdr &header)
{
    for (unsigned i = 0; i < header.e_shnum; ++i) {
        const size_t at = header.e_shoff + i * sizeof(Elf32_Shdr);
        if (fieldAt<Elf32_Shdr>(bytes, at).sh_type == SHT_NOTE)
            return at;
    }
    ADD_FAILURE() << "the sensor image has no note section";
    return 0;
}

std::string loaderRefusal(const std::string &path)
{
    try {
        loadElfImage(path, mega::kDeviceName);
    } catch (const ImageError &error) {
        return error.what();
    }
    ADD_FAILURE() << path << " was accepted";
    return {};
}

// `ronny-emu run` with the file as the sensor unit's image: exit status 2
// and a message that names it.
void expectRunRefuses(const std::string &path, const std::string &why)
{
    const auto run = ronny::test::runProcess({RONNY_EMU_PROGRAM, "run", "--maze", bundledMaze("01-straight.txt"),
                                             "--seconds", "0.1", "--sensor", path});
    EXPECT_EQ(run.exitStatus, 2) << run.err;
    EXPECT_NE(run.err.find("ronny-emu: " + path + ": "), std::string::npos) << run.err;
    EXPECT_NE(run.err.find(why), std::string::npos) << run.err;
}

void expectRefused(const std::string &path, const std::string &why)
{
    const std::string message = loaderRefusal(path);
    EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(why), std::string::npos) << message;
    expectRunRefuses(path, why);
}

TEST(HostileImages, ASegmentWhoseOffsetAndSizeWrapIn32BitsIsRefused)
{
    // The first program header: offset 0xFFFFFF00 and 0x200 bytes add up
    // to 0x100 in 32 bits, inside the file.
    const std::string path = bentSensorImage("wrapping_segment.elf", [](std::vector<uint8_t> &bytes, const Elf32_Ehdr &h) {
        setField<uint32_t>(bytes, h.e_phoff + offsetof(Elf32_Phdr, p_offset), 0xFFFFFF00u);
        setField<uint32_t>(bytes, h.e_phoff + offsetof(Elf32_Phdr, p_filesz), 0x200u);
    });
    expectRefused(path, "segment 0 lies outside the file (offset 0xffffff00, 512 bytes");
}

TEST(HostileImages, ANoteSectionRunningPastTheEndIsRefused)
{
    // A note header in the file's last 12 bytes that announces a device
    // description past the end, and the note section pointing at it.
    const std::string path = bentSensorImage("note_past_end.elf", [](std::vector<uint8_t> &bytes, const Elf32_Ehdr &h) {
        const size_t note = noteSectionHeader(bytes, h);
        const auto end = static_cast<uint32_t>(bytes.size());
        for (uint32_t word : {4u, 32u, 1u}) // name size, description size, type: avr-libc's device note
            bytes.insert(bytes.end(), reinterpret_cast<const uint8_t *>(&word), reinterpret_cast<const uint8_t *>(&word) + 4);
        setField<uint32_t>(bytes, note + offsetof(Elf32_Shdr, sh_offset), end);
        setField<uint32_t>(bytes, note + offsetof(Elf32_Shdr, sh_size), 0x100u);
    });
    expectRefused(path, "(note) lies outside the file");
}

TEST(HostileImages, HeaderTablesPastTheEndAreRefused)
{
    const std::string sections = bentSensorImage("sections_past_end.elf", [](std::vector<uint8_t> &bytes, const Elf32_Ehdr &) {
        setField<uint32_t>(bytes, offsetof(Elf32_Ehdr, e_shoff), 0xFFFFFFF0u);
    });
    expectRefused(sections, "the section header table lies outside the file");
    const std::string segments = bentSensorImage("segments_past_end.elf", [](std::vector<uint8_t> &bytes, const Elf32_Ehdr &) {
        setField<uint16_t>(bytes, offsetof(Elf32_Ehdr, e_phnum), 0xFFFF);
    });
    expectRefused(segments, "the program header table lies outside the file");
}

TEST(HostileImages, ASegmentBeyondTheFlashIsRefused)
{
    const std::string path = bentSensorImage("beyond_flash.elf", [](std::vector<uint8_t> &bytes, const Elf32_Ehdr &h) {
        setField<uint32_t>(bytes, h.e_phoff + offsetof(Elf32_Phdr, p_paddr), 0x1FF00u);
    });
    expectRefused(path, "does not fit the 128 KiB of flash");
}

TEST(HostileImages, DevZeroIsNotAnImage)
{
    expectRefused("/dev/zero", "not a regular file");
    // `ronny mission --emulated` passes the refusal on (it runs ronny-emu).
    const auto mission = ronny::test::runProcess({RONNY_CLI_PROGRAM, "mission", "--emulated", "--maze",
                                                 bundledMaze("01-straight.txt"), "--sensor", "/dev/zero"});
    EXPECT_EQ(mission.exitStatus, 2) << mission.err;
    EXPECT_NE(mission.err.find("/dev/zero: not a regular file"), std::string::npos) << mission.err;
}

TEST(HostileImages, APipeIsRefusedWithoutWaitingForAWriter)
{
    const std::string path = workPath("image_pipe.elf");
    unlink(path.c_str());
    ASSERT_EQ(mkfifo(path.c_str(), 0600), 0) << std::strerror(errno);
    expectRefused(path, "not a regular file");
    unlink(path.c_str());
}

TEST(HostileImages, ADirectoryIsNotAnImage)
{
    expectRefused(std::string(RONNY_EMU_WORK_DIR), "a directory");
}

TEST(HostileImages, AFileLargerThanAnyImageIsRefusedUnread)
{
    // A real image's header, then sparse to 9 MiB (nothing written past the image).
    const std::string path = bentSensorImage("huge.elf", [](std::vector<uint8_t> &, const Elf32_Ehdr &) {});
    ASSERT_EQ(truncate(path.c_str(), static_cast<off_t>(kMaxImageBytes + 1024 * 1024)), 0) << std::strerror(errno);
    expectRefused(path, std::to_string(kMaxImageBytes + 1024 * 1024) + " bytes: larger than any firmware image (at most 8 MiB)");
    unlink(path.c_str());
}

TEST(HostileImages, BytesInMemoryAreCheckedAsAFileIs)
{
    std::vector<uint8_t> bytes = imageBytes(projectImage(Unit::Sensor));
    const auto header = fieldAt<Elf32_Ehdr>(bytes, 0);
    setField<uint32_t>(bytes, header.e_phoff + offsetof(Elf32_Phdr, p_offset), 0xFFFFFF00u);
    setField<uint32_t>(bytes, header.e_phoff + offsetof(Elf32_Phdr, p_filesz), 0x200u);
    EXPECT_THROW(parseElfImage(bytes, "in memory", mega::kDeviceName), ImageError);
    std::vector<uint8_t> huge = imageBytes(projectImage(Unit::Sensor));
    huge.resize(kMaxImageBytes + 1);
    try {
        parseElfImage(huge, "in memory", mega::kDeviceName);
        ADD_FAILURE() << "an image past the limit was accepted";
    } catch (const ImageError &error) {
        EXPECT_NE(std::string(error.what()).find("larger than any firmware image"), std::string::npos) << error.what();
    }
    // The image itself, unbent, loads from memory as from its file.
    const ElfImage fromFile = loadElfImage(projectImage(Unit::Sensor), mega::kDeviceName);
    const ElfImage fromMemory = parseElfImage(imageBytes(projectImage(Unit::Sensor)), "sensor", mega::kDeviceName);
    EXPECT_EQ(fromMemory.flash, fromFile.flash);
    EXPECT_EQ(fromMemory.symbols, fromFile.symbols);
}

} // namespace
} // namespace ronny::emu::test
