/*
 * The communication unit on the ATmega1284P (18.432 MHz, the clock that
 * divides 115200 baud exactly): wires the portable core (firmware/core/comm)
 * to the UART (Bluetooth module), the bus and the buzzer.
 */
#include <avr/interrupt.h>

#include "avr/comm/comm_buzzer.h"
#include "avr/comm/comm_pins.h"
#include "avr/common/clock.h"
#include "avr/common/twi.h"
#include "avr/common/uart.h"
#include "core/bus/bus_address.h"
#include "core/comm/comm_unit.h"

static comm_unit unit;

/* The bus and UART counters for the core's bus health report (0xB1). */
static void read_link_counters(void *context, comm_link_counters *counters)
{
    twi_counters bus;
    uart_counters serial;
    (void)context;
    twi_get_counters(&bus);
    uart_get_counters(&serial);
    counters->arbitration_lost = bus.transmit.arbitration_lost;
    counters->retries = bus.transmit.retries;
    counters->frames_lost = bus.transmit.dropped + bus.transmit_rejected + bus.receive_rejected +
                            bus.receive_too_long;
    counters->uart_bytes_lost =
        (uint32_t)serial.rx_overflows + serial.data_overruns + serial.frame_errors;
}

static void hand_over_pc_bytes(uint32_t now_ms)
{
    uint8_t byte;
    while (uart_read(&byte)) {
        comm_unit_uart_byte(&unit, byte, now_ms);
    }
}

static void hand_over_bus_frames(uint32_t now_ms)
{
    bus_frame frame;
    while (twi_receive(&frame)) {
        comm_unit_bus_frame(&unit, frame.data, frame.length, now_ms);
    }
}

int main(void)
{
    comm_unit_outputs outputs;
    outputs.context = 0;
    outputs.bus_send = twi_send;
    outputs.uart_write = uart_write;
    outputs.set_tone = comm_buzzer_set_tone;
    outputs.read_link_counters = read_link_counters;

    COMM_UNUSED_PULLUP_PORT |= (uint8_t)(1u << COMM_UNUSED_PULLUP_BIT);
    clock_init(F_CPU);
    uart_init(F_CPU, UART_BAUD);
    twi_init(BUS_ADDRESS_COMM, F_CPU, TWI_SCL_HZ);
    comm_buzzer_init();
    comm_unit_init(&unit, &outputs, clock_now_ms());
    sei();

    for (;;) {
        uint32_t now_ms = clock_now_ms();
        hand_over_pc_bytes(now_ms);
        hand_over_bus_frames(now_ms);
        comm_unit_tick(&unit, now_ms);
        comm_unit_note_ticks(&unit, comm_buzzer_take_note_ticks());
    }
}
