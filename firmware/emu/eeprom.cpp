#include "emu/eeprom.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace ronny::emu {

namespace {
constexpr uint8_t bit(int position) { return static_cast<uint8_t>(1u << position); }
constexpr uint8_t kErased = 0xFF;

std::runtime_error fileError(const std::string &path, const std::string &what)
{
    return std::runtime_error("EEPROM file " + path + ": " + what);
}
} // namespace

EepromFile::EepromFile() : bytes_(mega::kEepromSize, kErased) {}

EepromFile EepromFile::open(const std::string &path)
{
    EepromFile file;
    file.path_ = path;
    std::error_code error;
    if (!std::filesystem::exists(path, error))
        return file; // blank, created at the first write
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw fileError(path, std::string("cannot be read: ") + std::strerror(errno));
    std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.size() != mega::kEepromSize)
        throw fileError(path, "has " + std::to_string(bytes.size()) + " bytes, not the " +
                                  std::to_string(mega::kEepromSize) +
                                  " of an ATmega1284P EEPROM image (left as it is; move it away to start blank)");
    file.bytes_ = std::move(bytes);
    file.existed_ = true;
    return file;
}

void EepromFile::store(unsigned address, uint8_t value)
{
    bytes_.at(address) = value;
    if (path_.empty())
        return;
    const std::string temporary = path_ + ".new";
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char *>(bytes_.data()), static_cast<std::streamsize>(bytes_.size()));
        if (!out)
            throw fileError(temporary, "cannot be written");
    }
    std::error_code error;
    std::filesystem::rename(temporary, path_, error);
    if (error)
        throw fileError(path_, "cannot be replaced: " + error.message());
    existed_ = true;
}

Eeprom::Eeprom(Chip &chip, EepromFile contents)
    : chip_(chip), contents_(std::move(contents)),
      ready_(std::make_unique<InterruptLine>(chip, mega::vector::kEeReady, RegisterBit{mega::kEecr, mega::kEerie},
                                             RegisterBit{}))
{
    for (mega::Address reg : {mega::kEecr, mega::kEedr, mega::kEearl, mega::kEearh})
        chip_.reg(reg) = 0;
    chip_.onRead(mega::kEecr, [this] {
        uint8_t value = chip_.reg(mega::kEecr);
        if (mempeUntil_ && chip_.exactCycle() > *mempeUntil_) {
            mempeUntil_.reset();
            value = static_cast<uint8_t>(value & ~bit(mega::kEempe));
            chip_.reg(mega::kEecr) = value;
        }
        return value;
    });
    chip_.onWrite(mega::kEecr, [this](uint8_t value) { writeControl(value); });
    for (mega::Address reg : {mega::kEedr, mega::kEearl, mega::kEearh}) {
        chip_.onRead(reg, [this, reg] { return chip_.reg(reg); });
        chip_.onWrite(reg, [this, reg](uint8_t value) {
            if (busy_) {
                chip_.warn("EEAR or EEDR written while an EEPROM write runs (the datasheet forbids it): ignored");
                return;
            }
            chip_.reg(reg) = reg == mega::kEearh ? static_cast<uint8_t>(value & 0x0F) : value;
        });
    }
    ready_->setRequest(true); // EEPE is 0: ready
}

unsigned Eeprom::address() const
{
    return (static_cast<unsigned>(chip_.reg(mega::kEearh) & 0x0F) << 8) | chip_.reg(mega::kEearl);
}

void Eeprom::writeControl(uint8_t value)
{
    uint8_t &eecr = chip_.reg(mega::kEecr);
    const uint64_t now = chip_.exactCycle();
    const bool mempeSet = mempeUntil_ && now <= *mempeUntil_;
    // EEPM may only change while no write runs; EERIE always.
    uint8_t kept = static_cast<uint8_t>(eecr & (bit(mega::kEepe) | bit(mega::kEempe)));
    const uint8_t modeBits = bit(mega::kEepm0) | bit(mega::kEepm1);
    const uint8_t mode = busy_ ? static_cast<uint8_t>(eecr & modeBits) : static_cast<uint8_t>(value & modeBits);
    if (!mempeSet)
        kept = static_cast<uint8_t>(kept & ~bit(mega::kEempe));
    eecr = static_cast<uint8_t>(kept | mode | (value & bit(mega::kEerie)));
    if ((value & bit(mega::kEepe)) && mempeSet && !busy_) {
        startWrite(static_cast<uint8_t>(mode >> mega::kEepm0));
    } else if ((value & bit(mega::kEempe)) && !(value & bit(mega::kEepe))) {
        // Cleared by the hardware four cycles later.
        mempeUntil_ = now + mega::kEempeCycles;
        eecr = static_cast<uint8_t>(eecr | bit(mega::kEempe));
    }
    if (value & bit(mega::kEere))
        read();
    ready_->refresh();
}

void Eeprom::read()
{
    if (busy_) {
        chip_.warn("EEPROM read (EERE) while a write runs (the datasheet forbids it): ignored");
        return;
    }
    chip_.reg(mega::kEedr) = contents_.bytes()[address()];
}

void Eeprom::startWrite(uint8_t mode)
{
    busy_ = true;
    mempeUntil_.reset();
    uint8_t &eecr = chip_.reg(mega::kEecr);
    eecr = static_cast<uint8_t>((eecr | bit(mega::kEepe)) & ~bit(mega::kEempe));
    ready_->setRequest(false);
    const double ms = mode == 0 ? mega::kEepromEraseWriteMs : mega::kEepromHalfMs;
    const auto cycles = static_cast<uint64_t>(ms * 1e-3 * chip_.frequencyHz());
    const unsigned at = address();
    const uint8_t data = chip_.reg(mega::kEedr);
    chip_.at(chip_.exactCycle() + cycles, [this, at, data, mode] { finishWrite(at, data, mode); });
}

void Eeprom::finishWrite(unsigned at, uint8_t data, uint8_t mode)
{
    const uint8_t old = contents_.bytes()[at];
    uint8_t programmed = data; // 0: erase and write
    if (mode == 1)
        programmed = kErased; // erase only
    else if (mode == 2)
        programmed = static_cast<uint8_t>(old & data); // write only: bits can only go to 0
    try {
        contents_.store(at, programmed);
    } catch (const std::exception &error) {
        chip_.warn(error.what());
    }
    ++writes_;
    busy_ = false;
    uint8_t &eecr = chip_.reg(mega::kEecr);
    eecr = static_cast<uint8_t>(eecr & ~bit(mega::kEepe));
    ready_->setRequest(true);
}

} // namespace ronny::emu
