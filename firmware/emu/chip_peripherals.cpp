#include "emu/chip_peripherals.hpp"

namespace ronny::emu {

ChipPeripherals::ChipPeripherals(Chip &chip, I2cWire &wire, BusClock &clock, const AnalogBoard &analog,
                                 EepromFile eepromContents)
    : gpio(chip), adc(chip, analog.adcInput, analog.arefMillivolts, analog.arefDriven),
      comparator(chip, analog.adcInput), usart(chip, gpio), twi(chip, wire, clock),
      eeprom(chip, std::move(eepromContents))
{
    for (int index = 0; index < 4; ++index)
        timers[static_cast<size_t>(index)] = std::make_unique<Timer>(chip, gpio, timerSpec(index));
}

} // namespace ronny::emu
