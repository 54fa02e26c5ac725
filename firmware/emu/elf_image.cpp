#include "emu/elf_image.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <elf.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "emu/atmega1284p.hpp"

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

std::string hex(uint64_t value)
{
    char text[24];
    std::snprintf(text, sizeof text, "0x%llx", static_cast<unsigned long long>(value));
    return text;
}

[[noreturn]] void refuseSize(const std::string &path, uint64_t size)
{
    refuse(path, std::to_string(size) + " bytes: larger than any firmware image (at most " +
                     std::to_string(kMaxImageBytes / (1024 * 1024)) + " MiB)");
}

// The bytes [offset, offset + size) of the file, or a refusal naming what
// lies outside it. 64-bit sums: 32-bit ELF fields cannot wrap here.
struct Span {
    const uint8_t *data;
    uint64_t size;
};
Span within(const std::vector<uint8_t> &file, uint64_t offset, uint64_t size, const std::string &path,
            const std::string &what)
{
    if (offset > file.size() || size > file.size() - offset) {
        refuse(path, what + " lies outside the file (offset " + hex(offset) + ", " + std::to_string(size) +
                         " bytes; the file has " + std::to_string(file.size()) + ")");
    }
    return {file.data() + offset, size};
}

template <typename T> T readAt(Span span, uint64_t offset)
{
    T value;
    std::memcpy(&value, span.data + offset, sizeof(T));
    return value;
}

// A table of `count` entries of `entrySize` bytes at `offset`, each at
// least sizeof(Entry).
template <typename Entry>
Span table(const std::vector<uint8_t> &file, uint64_t offset, uint64_t count, uint64_t entrySize,
           const std::string &path, const std::string &what)
{
    if (count > 0 && entrySize != sizeof(Entry))
        refuse(path, what + " entries of " + std::to_string(entrySize) + " bytes, not " +
                         std::to_string(sizeof(Entry)) + ": not an ELF32 file");
    return within(file, offset, count * entrySize, path, what);
}

// The device name in avr-libc's note: six words of memory layout, the
// length of the offset table (itself included), the offsets, the strings.
// Stops at the first note that does not fit its section.
std::string deviceFromNote(Span note)
{
    uint64_t at = 0;
    while (at + 12 <= note.size) {
        const auto nameSize = readAt<uint32_t>(note, at);
        const auto descSize = readAt<uint32_t>(note, at + 4);
        const auto type = readAt<uint32_t>(note, at + 8);
        const uint64_t name = at + 12;
        const uint64_t desc = name + ((uint64_t{nameSize} + 3) & ~uint64_t{3});
        if (desc > note.size || descSize > note.size - desc)
            break;
        const uint64_t descEnd = desc + descSize;
        if (type == kAvrNoteType && nameSize >= 3 && std::memcmp(note.data + name, "AVR", 3) == 0 &&
            descSize >= 8 * 4) {
            const uint64_t tableLength = readAt<uint32_t>(note, desc + 6 * 4);
            const uint64_t firstOffset = readAt<uint32_t>(note, desc + 7 * 4);
            const uint64_t text = desc + 6 * 4 + tableLength + firstOffset;
            if (tableLength >= 8 && text < descEnd) {
                const auto *begin = reinterpret_cast<const char *>(note.data + text);
                return std::string(begin, strnlen(begin, descEnd - text));
            }
        }
        at = desc + ((uint64_t{descSize} + 3) & ~uint64_t{3});
    }
    return {};
}

void readSymbols(const std::vector<uint8_t> &file, const Elf32_Ehdr &header, Span sections, unsigned index,
                 const Elf32_Shdr &symtab, const std::string &path, ElfImage &image)
{
    const std::string what = "section " + std::to_string(index) + " (symbol table)";
    const Span symbols = within(file, symtab.sh_offset, symtab.sh_size, path, what);
    if (symtab.sh_link >= header.e_shnum)
        refuse(path, what + " links to section " + std::to_string(symtab.sh_link) + " of " +
                         std::to_string(header.e_shnum));
    const auto stringsHeader = readAt<Elf32_Shdr>(sections, uint64_t{symtab.sh_link} * sizeof(Elf32_Shdr));
    const Span strings = within(file, stringsHeader.sh_offset, stringsHeader.sh_size, path,
                                "section " + std::to_string(symtab.sh_link) + " (symbol names)");
    for (uint64_t at = 0; at + sizeof(Elf32_Sym) <= symbols.size; at += sizeof(Elf32_Sym)) {
        const auto symbol = readAt<Elf32_Sym>(symbols, at);
        if (symbol.st_name == 0 || symbol.st_name >= strings.size)
            continue;
        const auto *text = reinterpret_cast<const char *>(strings.data + symbol.st_name);
        image.symbols.emplace(std::string(text, strnlen(text, strings.size - symbol.st_name)), symbol.st_value);
    }
}

void loadSegments(const std::vector<uint8_t> &file, const Elf32_Ehdr &header, const std::string &path,
                  ElfImage &image)
{
    const Span segments =
        table<Elf32_Phdr>(file, header.e_phoff, header.e_phnum, header.e_phentsize, path, "the program header table");
    for (unsigned i = 0; i < header.e_phnum; ++i) {
        const auto segment = readAt<Elf32_Phdr>(segments, uint64_t{i} * sizeof(Elf32_Phdr));
        if (segment.p_type != PT_LOAD || segment.p_filesz == 0)
            continue;
        // .data is linked for the data space but stored in flash after .text:
        // its load (physical) address is the flash address.
        const uint64_t address = segment.p_paddr;
        if (address >= kDataSpaceBase)
            continue; // RAM without a flash copy, EEPROM, fuses, lock bits, signature: not flash
        const std::string what = "segment " + std::to_string(i);
        const Span bytes = within(file, segment.p_offset, segment.p_filesz, path, what);
        const uint64_t end = address + bytes.size;
        if (end > mega::kFlashBytes)
            refuse(path, what + " (flash " + hex(address) + " to " + hex(end) + ") does not fit the " +
                             std::to_string(mega::kFlashBytes / 1024) + " KiB of flash");
        if (end > image.flash.size())
            image.flash.resize(end, 0xFF);
        std::memcpy(image.flash.data() + address, bytes.data, bytes.size);
        image.codeEnd = std::max(image.codeEnd, static_cast<uint32_t>(end));
    }
}

// The ELF header of the first bytes, checked to be an AVR executable's.
Elf32_Ehdr checkedHeader(const uint8_t *bytes, size_t size, const std::string &path)
{
    if (size < sizeof(Elf32_Ehdr) || std::memcmp(bytes, ELFMAG, SELFMAG) != 0)
        refuse(path, "not an ELF file (a firmware image is the .elf avr-gcc links, not a .hex or a text file)");
    Elf32_Ehdr header;
    std::memcpy(&header, bytes, sizeof header);
    if (header.e_ident[EI_CLASS] != ELFCLASS32 || header.e_ident[EI_DATA] != ELFDATA2LSB)
        refuse(path, "not a 32-bit little-endian ELF file, so not an AVR image");
    if (header.e_machine != EM_AVR)
        refuse(path, "an ELF file for another processor (machine " + std::to_string(header.e_machine) +
                         "), not for an 8-bit AVR");
    if (header.e_type != ET_EXEC)
        refuse(path, "not a linked executable (an object file or library?)");
    return header;
}

// Reads up to `limit` bytes into `bytes` from where it ends; false (and
// the reason) on a read error.
bool readMore(int fd, std::vector<uint8_t> &bytes, size_t limit, std::string &problem)
{
    size_t length = bytes.size();
    bytes.resize(limit);
    while (length < limit) {
        const ssize_t got = read(fd, bytes.data() + length, limit - length);
        if (got < 0 && errno == EINTR)
            continue;
        if (got < 0) {
            problem = "cannot read the image (" + std::string(std::strerror(errno)) + ")";
            break;
        }
        if (got == 0)
            break;
        length += static_cast<size_t>(got);
    }
    bytes.resize(length);
    return problem.empty();
}

// The file's bytes: its header is checked first (a program for another
// processor says so, whatever its size), then its size, then it is read
// to at most one byte past the limit (a file that grows meanwhile is
// refused too).
std::vector<uint8_t> readImageFile(const std::string &path)
{
    // Non-blocking, so that a FIFO is refused rather than waited on.
    const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0)
        refuse(path, "cannot open the image (" + std::string(std::strerror(errno)) + ")");
    struct stat status {};
    std::vector<uint8_t> bytes;
    std::string problem;
    if (fstat(fd, &status) != 0) {
        problem = "cannot read the image (" + std::string(std::strerror(errno)) + ")";
    } else if (S_ISDIR(status.st_mode)) {
        problem = "a directory, not a firmware image";
    } else if (!S_ISREG(status.st_mode)) {
        problem = "not a regular file (a device, pipe or socket): a firmware image is the .elf file avr-gcc links";
    } else if (readMore(fd, bytes, sizeof(Elf32_Ehdr), problem)) {
        try {
            checkedHeader(bytes.data(), bytes.size(), path);
            if (static_cast<uint64_t>(status.st_size) > kMaxImageBytes)
                refuseSize(path, static_cast<uint64_t>(status.st_size));
        } catch (const ImageError &) {
            close(fd);
            throw;
        }
        readMore(fd, bytes, static_cast<size_t>(kMaxImageBytes) + 1, problem);
    }
    close(fd);
    if (!problem.empty())
        refuse(path, problem);
    return bytes;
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
        if (auto address = symbol(name); address && *address >= kDataSpaceBase && *address < kDataSpaceEnd)
            return static_cast<uint16_t>(*address - kDataSpaceBase);
    }
    return 0;
}

ElfImage parseElfImage(const std::vector<uint8_t> &file, const std::string &path, const std::string &expectedDevice)
{
    const Elf32_Ehdr header = checkedHeader(file.data(), file.size(), path);
    if (file.size() > kMaxImageBytes)
        refuseSize(path, file.size());

    ElfImage image;
    image.path = path;
    const Span sections =
        table<Elf32_Shdr>(file, header.e_shoff, header.e_shnum, header.e_shentsize, path, "the section header table");
    for (unsigned i = 0; i < header.e_shnum; ++i) {
        const auto section = readAt<Elf32_Shdr>(sections, uint64_t{i} * sizeof(Elf32_Shdr));
        if (section.sh_type == SHT_NOTE && image.device.empty()) {
            const Span note =
                within(file, section.sh_offset, section.sh_size, path, "section " + std::to_string(i) + " (note)");
            image.device = deviceFromNote(note);
        }
        if (section.sh_type == SHT_SYMTAB && section.sh_entsize == sizeof(Elf32_Sym))
            readSymbols(file, header, sections, i, section, path, image);
    }
    if (image.device.empty())
        refuse(path, "the image does not say which device it was built for (no avr-libc device note); "
                     "build it with avr-gcc -mmcu=" + expectedDevice);
    if (image.device != expectedDevice)
        refuse(path, "built for the " + image.device + ", but the robot's units are " + expectedDevice + "s");

    loadSegments(file, header, path, image);
    if (image.flash.empty())
        refuse(path, "the image has no code");
    return image;
}

ElfImage loadElfImage(const std::string &path, const std::string &expectedDevice)
{
    return parseElfImage(readImageFile(path), path, expectedDevice);
}

} // namespace ronny::emu
