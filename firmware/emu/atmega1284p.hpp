// The ATmega1284P facts the emulated peripherals need: register addresses in
// the data space (I/O address + 0x20 where the datasheet gives an I/O
// address), bit positions and interrupt vector numbers, as the datasheet's
// register summary and vector table give them. The test register_map_test
// compares every value with avr-libc's <avr/iom1284p.h>.
#ifndef RONNY_EMU_ATMEGA1284P_HPP
#define RONNY_EMU_ATMEGA1284P_HPP

#include <cstdint>

namespace ronny::emu::mega {

using Address = uint16_t;

constexpr const char *kDeviceName = "atmega1284p";
constexpr uint32_t kFlashBytes = 128 * 1024;
constexpr Address kRamStart = 0x0100;
constexpr Address kRamEnd = 0x40FF; // 16 KiB of SRAM
constexpr Address kSpl = 0x5D;
constexpr Address kSph = 0x5E;
constexpr Address kSreg = 0x5F;
constexpr int kSregI = 7;

// ---- Ports A..D: PIN, DDR, PORT at 0x20 + 3 * port.
constexpr Address pinOf(int port) { return static_cast<Address>(0x20 + 3 * port); }
constexpr Address ddrOf(int port) { return static_cast<Address>(0x21 + 3 * port); }
constexpr Address portOf(int port) { return static_cast<Address>(0x22 + 3 * port); }
constexpr int kPortCount = 4;
constexpr Address kMcucr = 0x55;
constexpr int kMcucrPud = 4;

// ---- External and pin-change interrupts.
constexpr Address kEifr = 0x3C;
constexpr Address kEimsk = 0x3D;
constexpr Address kEicra = 0x69;
constexpr Address kPcifr = 0x3B;
constexpr Address kPcicr = 0x68;
constexpr Address pcmskOf(int port) { return static_cast<Address>(port < 3 ? 0x6B + port : 0x73); }

// ---- Timers. TIFRn at 0x35 + n, TIMSKn at 0x6E + n.
constexpr Address tifrOf(int timer) { return static_cast<Address>(0x35 + timer); }
constexpr Address timskOf(int timer) { return static_cast<Address>(0x6E + timer); }
constexpr Address kGtccr = 0x43;
constexpr int kGtccrPsrsync = 0;
constexpr int kGtccrPsrasy = 1;
constexpr Address kTccr0a = 0x44, kTccr0b = 0x45, kTcnt0 = 0x46, kOcr0a = 0x47, kOcr0b = 0x48;
constexpr Address kTccr1a = 0x80, kTccr1b = 0x81, kTccr1c = 0x82, kTcnt1 = 0x84, kIcr1 = 0x86,
                  kOcr1a = 0x88, kOcr1b = 0x8A;
constexpr Address kTccr2a = 0xB0, kTccr2b = 0xB1, kTcnt2 = 0xB2, kOcr2a = 0xB3, kOcr2b = 0xB4, kAssr = 0xB6;
constexpr Address kTccr3a = 0x90, kTccr3b = 0x91, kTccr3c = 0x92, kTcnt3 = 0x94, kIcr3 = 0x96,
                  kOcr3a = 0x98, kOcr3b = 0x9A;
// TIFR / TIMSK bits (the same in all four timers).
constexpr int kTov = 0, kOcfA = 1, kOcfB = 2, kIcf = 5;

// ---- ADC and analog comparator.
constexpr Address kAdcl = 0x78, kAdch = 0x79, kAdcsra = 0x7A, kAdcsrb = 0x7B, kAdmux = 0x7C, kDidr0 = 0x7E,
                  kDidr1 = 0x7F;
constexpr int kAdps0 = 0, kAdie = 3, kAdif = 4, kAdate = 5, kAdsc = 6, kAden = 7;
constexpr int kAdlar = 5, kRefs0 = 6, kRefs1 = 7;
constexpr int kAcme = 6;
constexpr Address kAcsr = 0x50;
constexpr int kAcis0 = 0, kAcis1 = 1, kAcic = 2, kAcie = 3, kAci = 4, kAco = 5, kAcbg = 6, kAcd = 7;
// The internal bandgap reference, which both the ADC (channel 30) and the
// comparator (ACBG) can select: the datasheet's nominal 1.1 V.
constexpr double kBandgapMillivolts = 1100.0;

// ---- USART0.
constexpr Address kUcsr0a = 0xC0, kUcsr0b = 0xC1, kUcsr0c = 0xC2, kUbrr0l = 0xC4, kUbrr0h = 0xC5, kUdr0 = 0xC6;
constexpr int kMpcm = 0, kU2x = 1, kUpe = 2, kDor = 3, kFe = 4, kUdre = 5, kTxc = 6, kRxc = 7;
constexpr int kTxb8 = 0, kRxb8 = 1, kUcsz2 = 2, kTxen = 3, kRxen = 4, kUdrie = 5, kTxcie = 6, kRxcie = 7;
constexpr int kUcsz0 = 1, kUsbs = 3, kUpm0 = 4, kUmsel0 = 6;

// ---- EEPROM: 4 KiB; EECR bits. Programming times of the datasheet's
// table "EEPROM Mode Bits": erase and write 3.4 ms, erase or write alone
// 1.8 ms; EEPE must follow EEMPE within four clock cycles.
constexpr Address kEecr = 0x3F, kEedr = 0x40, kEearl = 0x41, kEearh = 0x42;
constexpr int kEere = 0, kEepe = 1, kEempe = 2, kEerie = 3, kEepm0 = 4, kEepm1 = 5;
constexpr unsigned kEepromSize = 4096;
constexpr double kEepromEraseWriteMs = 3.4, kEepromHalfMs = 1.8;
constexpr uint64_t kEempeCycles = 4;

// ---- TWI.
constexpr Address kTwbr = 0xB8, kTwsr = 0xB9, kTwar = 0xBA, kTwdr = 0xBB, kTwcr = 0xBC, kTwamr = 0xBD;
constexpr int kTwie = 0, kTwen = 2, kTwwc = 3, kTwsto = 4, kTwsta = 5, kTwea = 6, kTwint = 7;
constexpr int kTwgce = 0;

// ---- Interrupt vector numbers.
namespace vector {
constexpr uint8_t kInt0 = 1, kInt1 = 2, kInt2 = 3;
constexpr uint8_t kPcint0 = 4; // + port
constexpr uint8_t kTimer2CompA = 9, kTimer2CompB = 10, kTimer2Ovf = 11;
constexpr uint8_t kTimer1Capt = 12, kTimer1CompA = 13, kTimer1CompB = 14, kTimer1Ovf = 15;
constexpr uint8_t kTimer0CompA = 16, kTimer0CompB = 17, kTimer0Ovf = 18;
constexpr uint8_t kUsart0Rx = 20, kUsart0Udre = 21, kUsart0Tx = 22;
constexpr uint8_t kAnalogComp = 23, kAdc = 24, kEeReady = 25, kTwi = 26;
constexpr uint8_t kTimer3Capt = 31, kTimer3CompA = 32, kTimer3CompB = 33, kTimer3Ovf = 34;
} // namespace vector

} // namespace ronny::emu::mega

#endif
