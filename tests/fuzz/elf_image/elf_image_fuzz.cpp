// libFuzzer target for the emulator's image loader (firmware/emu/
// elf_image.cpp) on any bytes: an image it accepts fits the flash and was
// built for the ATmega1284P; anything else is refused with an ImageError
// that names the file. Seeds: the project's three images and variants of
// one with header fields at every boundary (elf_image_seeds.cpp); the
// size limit is past kMaxImageBytes.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "emu/atmega1284p.hpp"
#include "emu/elf_image.hpp"

using namespace ronny::emu;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, std::size_t size)
{
    const std::vector<uint8_t> file(data, data + size);
    try {
        const ElfImage image = parseElfImage(file, "fuzz.elf", mega::kDeviceName);
        if (image.device != mega::kDeviceName || image.flash.empty() || image.flash.size() > mega::kFlashBytes ||
            image.codeEnd != image.flash.size() || size > kMaxImageBytes)
            std::abort();
    } catch (const ImageError &error) {
        if (std::string(error.what()).rfind("fuzz.elf: ", 0) != 0)
            std::abort();
    }
    return 0;
}
