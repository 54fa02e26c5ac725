/*
 * The control unit on the ATmega1284P (20 MHz): wires the portable core
 * (firmware/core/control) to the chip. Interrupts receive bus frames (TWI)
 * and count 500 Hz ticks; this loop hands both to the core with the time,
 * and polls the start button and the mode switch at every tick (the core
 * debounces the button and decides what a press is: control_start_watch.h).
 */
#include <avr/interrupt.h>

#include "avr/common/avr_eeprom.h"
#include "avr/common/clock.h"
#include "avr/common/twi.h"
#include "avr/control/control_hardware.h"
#include "core/bus/bus_address.h"
#include "core/control/control_debounce.h"
#include "core/control/control_unit.h"

static control_unit unit;
static control_debounce mode_switch;

static control_mode mode_of(uint8_t autonomous)
{
    return autonomous ? CONTROL_MODE_AUTONOMOUS : CONTROL_MODE_MANUAL;
}

static void hand_over_bus_frames(void)
{
    bus_frame frame;
    while (twi_receive(&frame)) {
        control_bus_frame(&unit, frame.data, frame.length, clock_now_ms());
    }
}

static void poll_inputs(uint32_t now_ms)
{
    if (control_debounce_poll(&mode_switch, control_hardware_switch_autonomous())) {
        control_mode_switch(&unit, mode_of(mode_switch.level), now_ms);
    }
    control_start_button_level(&unit, control_hardware_start_level(), now_ms);
}

static void run_ticks(void)
{
    for (uint16_t ticks = control_hardware_take_ticks(); ticks > 0u; --ticks) {
        uint32_t now_ms = clock_now_ms();
        poll_inputs(now_ms);
        control_tick(&unit, now_ms);
        /* Frames that arrived meanwhile go first, so the core's view of
         * the sensors is never a tick behind. */
        hand_over_bus_frames();
    }
}

int main(void)
{
    static const control_io io = {twi_send, control_hardware_set_motors,
                                  control_hardware_set_claw, control_hardware_set_leds};
    control_hardware_init();
    clock_init(F_CPU);
    twi_init(BUS_ADDRESS_CONTROL, F_CPU, TWI_SCL_HZ);
    control_init(&unit, &io, 0);
    control_attach_eeprom(&unit, &avr_eeprom);
    control_debounce_init(&mode_switch, control_hardware_switch_autonomous());
    sei();
    control_mode_switch(&unit, mode_of(mode_switch.level), clock_now_ms());
    for (;;) {
        hand_over_bus_frames();
        run_ticks();
    }
}
