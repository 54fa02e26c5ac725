// A firmware image as avr-gcc writes it (ELF32, EM_AVR): the bytes that go
// into flash, the symbols, and the device the image was built for (from the
// .note.gnu.avr.deviceinfo note avr-libc adds). Loading refuses, with a
// message that names the file, anything that is not an AVR executable for
// the ATmega1284P: a file that is not a regular file (a device such as
// /dev/zero, a pipe), one above kMaxImageBytes, and every table, section
// or segment that does not lie inside the file or whose code does not fit
// the flash.
#ifndef RONNY_EMU_ELF_IMAGE_HPP
#define RONNY_EMU_ELF_IMAGE_HPP

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ronny::emu {

// The largest image file read. The chip's flash is 128 KiB; the project's
// images are 32-60 KB, and 100-205 KB built with -g3 (debug information of
// about ten times their code), so an image that filled the flash with -g3
// would be about 1.3 MB. 8 MiB leaves room for any real image and refuses
// an endless or huge file before reading it.
constexpr uint64_t kMaxImageBytes = 8 * 1024 * 1024;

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
// The same for a file's bytes (`path` names it in the messages).
ElfImage parseElfImage(const std::vector<uint8_t> &file, const std::string &path, const std::string &expectedDevice);

} // namespace ronny::emu

#endif
