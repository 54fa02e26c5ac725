/* Test image: the EEPROM's write enable window. EEPE starts a write only
 * within four clock cycles of setting EEMPE (the datasheet's safety
 * sequence). Three attempts, with interrupts off:
 *
 *   address 0, 0x11: EEMPE, then EEPE at the next instruction: written
 *   address 1, 0x22: EEMPE, eight cycles of NOP, then EEPE: ignored
 *   address 2, 0x33: EEPE without EEMPE: ignored
 *
 * PB0 is high while the first write runs (from EEPE until the EEPROM
 * clears it), then high again once all three attempts are over. */
#include <avr/io.h>
#include <stdint.h>

static void load(uint16_t address, uint8_t data)
{
    EEAR = address;
    EEDR = data;
}

int main(void)
{
    const uint8_t master = _BV(EEMPE);
    const uint8_t both = _BV(EEMPE) | _BV(EEPE);
    const uint8_t enable = _BV(EEPE);
    DDRB = _BV(PB0);
    __asm__ __volatile__("cli");

    load(0, 0x11);
    __asm__ __volatile__("out %[eecr], %[master]\n\t"
                         "out %[eecr], %[both]\n\t"
                         :
                         : [eecr] "I"(_SFR_IO_ADDR(EECR)), [master] "r"(master), [both] "r"(both));
    PORTB = _BV(PB0);
    while (EECR & _BV(EEPE)) {
    }
    PORTB = 0;

    load(1, 0x22);
    __asm__ __volatile__("out %[eecr], %[master]\n\t"
                         "nop\n\tnop\n\tnop\n\tnop\n\tnop\n\tnop\n\tnop\n\tnop\n\t"
                         "out %[eecr], %[enable]\n\t"
                         :
                         : [eecr] "I"(_SFR_IO_ADDR(EECR)), [master] "r"(master), [enable] "r"(enable));
    while (EECR & _BV(EEPE)) {
    }

    load(2, 0x33);
    EECR = _BV(EEPE);
    while (EECR & _BV(EEPE)) {
    }

    PORTB = _BV(PB0);
    for (;;) {
    }
}
