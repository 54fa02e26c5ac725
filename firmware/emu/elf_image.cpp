#include "emu/elf_image.hpp"

#include <cstring>
#include <elf.h>
#include <fstream>
#include <iterator>

namespace ronny::emu {

namespace {

// AVR ELF addresses: flash at 0, the data space at 0x800000.
constexpr uint32_t kDataSpaceBase = 0x800000;
constexpr uint32_t kDataSpaceEnd = 0x810000;
constexpr uint32_t kAvrNoteType = 1;

[[noreturn]] void refuse(const std::string &path, const std::string &why)
{
    throw ImageError(path + ": " + why);
}

template <typename T> T readAt(const std::vector<uint8_t> &file, size_t offset, const std::string &path)
{
    if (offset > file.size() || file.size() - offset < sizeof(T))
        refuse(path, "truncated ELF file");
    T value;
    std::memcpy(&value, file.data() + offset, sizeof(T));
    return value;
}

std::vector<uint8_t> readWholeFile(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        refuse(path, "cannot open the image (" + std::string(std::strerror(errno)) + ")");
    return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The device name in avr-libc's note: six words of memory layout, the
// length of the offset table (itself included), the offsets, the strings.
std::string deviceFromNote(const std::vector<uint8_t> &file, size_t offset, size_t size, const std::string &path)
{
    size_t at = offset;
    const auto end = offset + size;
    while (at + 12 <= end) {
        const auto nameSize = readAt<uint32_t>(file, at, path);
        const auto descSize = readAt<uint32_t>(file, at + 4, path);
        const auto type = readAt<uint32_t>(file, at + 8, path);
        const size_t name = at + 12;
        const size_t desc = name + ((nameSize + 3) & ~3u);
        if (desc + descSize > end)
            break;
        if (type == kAvrNoteType && nameSize >= 3 && std::memcmp(file.data() + name, "AVR", 3) == 0 &&
            descSize >= 8 * 4) {
            const auto tableLength = readAt<uint32_t>(file, desc + 6 * 4, path);
            const auto firstOffset = readAt<uint32_t>(file, desc + 7 * 4, path);
            const size_t strings = desc + 6 * 4 + tableLength;
            const size_t text = strings + firstOffset;
            if (tableLength >= 8 && text < desc + descSize) {
                const auto *begin = reinterpret_cast<const char *>(file.data() + text);
                return std::string(begin, strnlen(begin, desc + descSize - text));
            }
        }
        at = desc + ((descSize + 3) & ~3u);
    }
    return {};
}

} // namespace

std::optional<uint32_t> ElfImage::symbol(const std::string &name) const
{
    const auto found = symbols.find(name);
    if (found == symbols.end())
        return std::nullopt;
    return found->second;
}

uint16_t ElfImage::dataEnd() const
{
    for (const char *name : {"__heap_start", "__bss_end", "_end"}) {
        if (auto address = symbol(name))
            return static_cast<uint16_t>(*address - kDataSpaceBase);
    }
    return 0;
}

ElfImage loadElfImage(const std::string &path, const std::string &expectedDevice)
{
    const std::vector<uint8_t> file = readWholeFile(path);
    if (file.size() < sizeof(Elf32_Ehdr) || std::memcmp(file.data(), ELFMAG, SELFMAG) != 0)
        refuse(path, "not an ELF file (a firmware image is the .elf avr-gcc links, not a .hex or a text file)");
    const auto header = readAt<Elf32_Ehdr>(file, 0, path);
    if (header.e_ident[EI_CLASS] != ELFCLASS32 || header.e_ident[EI_DATA] != ELFDATA2LSB)
        refuse(path, "not a 32-bit little-endian ELF file, so not an AVR image");
    if (header.e_machine != EM_AVR)
        refuse(path, "an ELF file for another processor (machine " + std::to_string(header.e_machine) +
                         "), not for an 8-bit AVR");
    if (header.e_type != ET_EXEC)
        refuse(path, "not a linked executable (an object file or library?)");

    ElfImage image;
    image.path = path;
    for (unsigned i = 0; i < header.e_shnum; ++i) {
        const auto section = readAt<Elf32_Shdr>(file, header.e_shoff + size_t{i} * header.e_shentsize, path);
        if (section.sh_type == SHT_NOTE && image.device.empty())
            image.device = deviceFromNote(file, section.sh_offset, section.sh_size, path);
        if (section.sh_type == SHT_SYMTAB && section.sh_entsize == sizeof(Elf32_Sym)) {
            const auto strings = readAt<Elf32_Shdr>(file, header.e_shoff + size_t{section.sh_link} * header.e_shentsize, path);
            for (size_t s = 0; s < section.sh_size / sizeof(Elf32_Sym); ++s) {
                const auto symbol = readAt<Elf32_Sym>(file, section.sh_offset + s * sizeof(Elf32_Sym), path);
                const size_t name = strings.sh_offset + symbol.st_name;
                if (symbol.st_name == 0 || name >= file.size())
                    continue;
                const auto *text = reinterpret_cast<const char *>(file.data() + name);
                image.symbols.emplace(std::string(text, strnlen(text, file.size() - name)), symbol.st_value);
            }
        }
    }
    if (image.device.empty())
        refuse(path, "the image does not say which device it was built for (no avr-libc device note); "
                     "build it with avr-gcc -mmcu=" + expectedDevice);
    if (image.device != expectedDevice)
        refuse(path, "built for the " + image.device + ", but the robot's units are " + expectedDevice + "s");

    for (unsigned i = 0; i < header.e_phnum; ++i) {
        const auto segment = readAt<Elf32_Phdr>(file, header.e_phoff + size_t{i} * header.e_phentsize, path);
        if (segment.p_type != PT_LOAD || segment.p_filesz == 0)
            continue;
        // .data is linked for the data space but stored in flash after .text:
        // its load (physical) address is the flash address.
        const uint32_t address = segment.p_paddr;
        if (address >= kDataSpaceBase && address < kDataSpaceEnd)
            continue; // initialised RAM without a flash copy: nothing to load
        if (address >= kDataSpaceBase)
            continue; // EEPROM, fuses, lock bits, signature: not flash
        if (segment.p_offset + segment.p_filesz > file.size())
            refuse(path, "truncated ELF file");
        const uint32_t end = address + segment.p_filesz;
        if (end > image.flash.size())
            image.flash.resize(end, 0xFF);
        std::memcpy(image.flash.data() + address, file.data() + segment.p_offset, segment.p_filesz);
        image.codeEnd = std::max(image.codeEnd, end);
    }
    if (image.flash.empty())
        refuse(path, "the image has no code");
    return image;
}

} // namespace ronny::emu
