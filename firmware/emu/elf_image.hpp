// A firmware image as avr-gcc writes it (ELF32, EM_AVR): the bytes that go
// into flash, the symbols, and the device the image was built for (from the
// .note.gnu.avr.deviceinfo note avr-libc adds). Loading refuses, with a
// message that names the file, anything that is not an AVR executable for
// the ATmega1284P.
#ifndef RONNY_EMU_ELF_IMAGE_HPP
#define RONNY_EMU_ELF_IMAGE_HPP

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ronny::emu {

class ImageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct ElfImage {
    std::string path;
    std::string device;          // e.g. "atmega1284p"
    std::vector<uint8_t> flash;  // from address 0; .text and the .data initial values
    uint32_t codeEnd = 0;        // first flash address past the loaded bytes
    std::map<std::string, uint32_t> symbols;

    std::optional<uint32_t> symbol(const std::string &name) const;
    // First data address after .data and .bss (where the heap would start).
    uint16_t dataEnd() const;
};

// Throws ImageError.
ElfImage loadElfImage(const std::string &path, const std::string &expectedDevice);

} // namespace ronny::emu

#endif
