// Everything this emulator models around one chip's CPU core: the ports
// with the external interrupts, the four timers, the ADC, the analog
// comparator, USART0, the TWI on the shared bus and the EEPROM. Each model takes over
// its registers from simavr's own (see chip.hpp).
#ifndef RONNY_EMU_CHIP_PERIPHERALS_HPP
#define RONNY_EMU_CHIP_PERIPHERALS_HPP

#include <array>
#include <memory>

#include "emu/adc.hpp"
#include "emu/analog_comparator.hpp"
#include "emu/chip.hpp"
#include "emu/eeprom.hpp"
#include "emu/gpio.hpp"
#include "emu/timer.hpp"
#include "emu/twi_port.hpp"
#include "emu/usart.hpp"

namespace ronny::emu {

// What the board puts on the analog pins (millivolts).
struct AnalogBoard {
    std::function<double(int channel)> adcInput; // ADC0..7
    double arefMillivolts = 5000.0;
    bool arefDriven = true; // AREF tied to +5 V on the robot's boards
};

class ChipPeripherals {
public:
    ChipPeripherals(Chip &chip, I2cWire &wire, BusClock &clock, const AnalogBoard &analog,
                    EepromFile eepromContents = EepromFile());

    Gpio gpio;
    std::array<std::unique_ptr<Timer>, 4> timers;
    Adc adc;
    AnalogComparator comparator;
    Usart usart;
    TwiPort twi;
    Eeprom eeprom;
};

} // namespace ronny::emu

#endif
