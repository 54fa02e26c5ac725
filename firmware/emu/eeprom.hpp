// The ATmega1284P's EEPROM as the datasheet describes it: EEARH/EEARL
// (12 bits: 4 KiB), EEDR, EECR. A read (EERE) puts the byte at EEAR into
// EEDR at once. A write needs EEMPE set first; EEPE then starts it only
// within four clock cycles, otherwise nothing happens (the hardware clears
// EEMPE after four cycles). EEPM1:0 choose erase and write (3.4 ms), erase
// only or write only (1.8 ms each); EEPE reads 1 until the byte is
// programmed, and the EE_READY interrupt (EERIE) requests while EEPE is 0.
// What the datasheet forbids (EEAR or EEDR changed, or a read started,
// while a write runs) is ignored and reported as a warning of the chip.
//
// The contents may live in a file (EepromFile): loaded when the chip is
// made, written back after every byte programmed, so a restart of the
// emulator keeps them.
#ifndef RONNY_EMU_EEPROM_HPP
#define RONNY_EMU_EEPROM_HPP

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "emu/chip.hpp"

namespace ronny::emu {

// One unit's EEPROM contents in a file of exactly 4096 bytes. A missing
// file is a blank (erased, 0xFF) EEPROM and is created at the first write;
// a file of another size is not an EEPROM image: EepromFile::open throws
// std::runtime_error saying so (nothing is overwritten).
class EepromFile {
public:
    // Throws std::runtime_error for a file of the wrong size or one that
    // cannot be read.
    static EepromFile open(const std::string &path);
    // Contents only in memory (no file): blank.
    EepromFile();

    const std::vector<uint8_t> &bytes() const { return bytes_; }
    const std::string &path() const { return path_; }
    bool existed() const { return existed_; }
    // Stores one byte and writes the file (whole, through a temporary file
    // and a rename, so a crash leaves the old or the new contents).
    // Throws std::runtime_error when the file cannot be written.
    void store(unsigned address, uint8_t value);

private:
    std::vector<uint8_t> bytes_;
    std::string path_;
    bool existed_ = false;
};

class Eeprom {
public:
    Eeprom(Chip &chip, EepromFile contents);

    const EepromFile &contents() const { return contents_; }
    // Bytes programmed since power-on.
    uint64_t writes() const { return writes_; }
    bool busy() const { return busy_; }

private:
    unsigned address() const;
    void writeControl(uint8_t value);
    void read();
    void startWrite(uint8_t mode);
    void finishWrite(unsigned address, uint8_t data, uint8_t mode);

    Chip &chip_;
    EepromFile contents_;
    std::unique_ptr<InterruptLine> ready_;
    std::optional<uint64_t> mempeUntil_; // EEMPE is set up to this cycle
    bool busy_ = false;
    uint64_t writes_ = 0;
};

} // namespace ronny::emu

#endif
