// Writes the seeds of the image loader's fuzz target (elf_image_fuzz.cpp):
// each image given, unchanged, and for the first one variants with one
// header field at a boundary each: the offsets and sizes of the header
// tables, of the first program header's segment, of the note and of the
// symbol table, and of the fields inside avr-libc's device note, at 0,
// just inside, at and just past the file's end, at the signed and unsigned
// 32-bit edges and where a 32-bit sum wraps; the table counts and entry
// sizes at 0, one off and their maximum.
//
//   elf_image_seeds OUTPUT_DIR IMAGE...
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <elf.h>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

using Bytes = std::vector<uint8_t>;

Bytes readFile(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

bool writeFile(const std::string &path, const Bytes &bytes)
{
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char *>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    return static_cast<bool>(out);
}

template <typename T> T get(const Bytes &bytes, size_t at)
{
    T value;
    std::memcpy(&value, bytes.data() + at, sizeof value);
    return value;
}

// The 32-bit values at the edges of a file of `size` bytes.
std::vector<uint32_t> edges32(size_t size)
{
    const auto n = static_cast<uint32_t>(size);
    return {0u, 1u, n - 1u, n, n + 1u, 0x7FFFFFFFu, 0x80000000u, 0xFFFFFF00u, 0xFFFFFFFFu, 0xFFFFFFFFu - n + 1u};
}

struct Writer {
    std::string dir;
    const Bytes &image;
    int written = 0;
    bool ok = true;

    template <typename T> void variant(const std::string &name, size_t at, T value)
    {
        if (at + sizeof value > image.size())
            return;
        Bytes bytes = image;
        std::memcpy(bytes.data() + at, &value, sizeof value);
        ok = writeFile(dir + "/" + name + "_" + std::to_string(written++), bytes) && ok;
    }
    void words32(const std::string &name, size_t at)
    {
        for (uint32_t value : edges32(image.size()))
            variant<uint32_t>(name, at, value);
    }
    void words16(const std::string &name, size_t at, uint16_t entry)
    {
        for (uint16_t value : {uint16_t{0}, uint16_t{1}, uint16_t(entry - 1), uint16_t(entry + 1), uint16_t{0xFFFF}})
            variant<uint16_t>(name, at, value);
    }
};

size_t sectionOfType(const Bytes &image, const Elf32_Ehdr &header, uint32_t type)
{
    for (unsigned i = 0; i < header.e_shnum; ++i) {
        const size_t at = header.e_shoff + i * sizeof(Elf32_Shdr);
        if (at + sizeof(Elf32_Shdr) <= image.size() && get<Elf32_Shdr>(image, at).sh_type == type)
            return at;
    }
    return image.size(); // none: its variants are skipped
}

} // namespace

int main(int argc, char **argv)
{
    if (argc < 3) {
        std::fprintf(stderr, "usage: elf_image_seeds OUTPUT_DIR IMAGE...\n");
        return 2;
    }
    const std::string dir = argv[1];
    for (int i = 2; i < argc; ++i) {
        if (!writeFile(dir + "/image_" + std::to_string(i - 2), readFile(argv[i]))) {
            std::fprintf(stderr, "elf_image_seeds: cannot write into %s\n", dir.c_str());
            return 1;
        }
    }
    const Bytes image = readFile(argv[2]);
    if (image.size() < sizeof(Elf32_Ehdr)) {
        std::fprintf(stderr, "elf_image_seeds: %s is no ELF file\n", argv[2]);
        return 1;
    }
    const auto header = get<Elf32_Ehdr>(image, 0);
    Writer out{dir, image};
    out.words32("phoff", offsetof(Elf32_Ehdr, e_phoff));
    out.words32("shoff", offsetof(Elf32_Ehdr, e_shoff));
    out.words16("phnum", offsetof(Elf32_Ehdr, e_phnum), header.e_phnum);
    out.words16("shnum", offsetof(Elf32_Ehdr, e_shnum), header.e_shnum);
    out.words16("phentsize", offsetof(Elf32_Ehdr, e_phentsize), sizeof(Elf32_Phdr));
    out.words16("shentsize", offsetof(Elf32_Ehdr, e_shentsize), sizeof(Elf32_Shdr));
    const size_t segment = header.e_phoff;
    for (const auto &[name, field] : {std::pair<const char *, size_t>{"p_offset", offsetof(Elf32_Phdr, p_offset)},
                                      {"p_filesz", offsetof(Elf32_Phdr, p_filesz)},
                                      {"p_paddr", offsetof(Elf32_Phdr, p_paddr)}})
        out.words32(name, segment + field);
    const size_t note = sectionOfType(image, header, SHT_NOTE);
    const size_t symtab = sectionOfType(image, header, SHT_SYMTAB);
    for (const auto &[name, section] : {std::pair<const char *, size_t>{"note", note}, {"symtab", symtab}}) {
        out.words32(std::string(name) + "_offset", section + offsetof(Elf32_Shdr, sh_offset));
        out.words32(std::string(name) + "_size", section + offsetof(Elf32_Shdr, sh_size));
    }
    out.words32("symtab_link", symtab + offsetof(Elf32_Shdr, sh_link));
    // Inside avr-libc's device note: its name and description sizes, and
    // the length of the description's offset table and its first offset.
    if (note < image.size()) {
        const size_t content = get<Elf32_Shdr>(image, note).sh_offset;
        if (content + 12 <= image.size()) {
            const size_t desc = content + 12 + ((get<uint32_t>(image, content) + 3u) & ~3u);
            out.words32("note_namesz", content);
            out.words32("note_descsz", content + 4);
            out.words32("note_table_length", desc + 6 * 4);
            out.words32("note_first_offset", desc + 7 * 4);
        }
    }
    if (!out.ok) {
        std::fprintf(stderr, "elf_image_seeds: cannot write into %s\n", dir.c_str());
        return 1;
    }
    std::printf("elf_image_seeds: %d images and %d variants in %s\n", argc - 2, out.written, dir.c_str());
    return 0;
}
