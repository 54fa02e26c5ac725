/*
 * The communication unit on the ATmega1284P (18.432 MHz, the clock that
 * divides 115200 baud exactly): wires the portable core (firmware/core/comm)
 * to the UART (Bluetooth module) and the bus.
 */
#include <avr/interrupt.h>

#include "bus_address.h"
#include "clock.h"
#include "comm_unit.h"
#include "twi.h"
#include "uart.h"

static comm_unit unit;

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

    clock_init(F_CPU);
    uart_init(F_CPU, UART_BAUD);
    twi_init(BUS_ADDRESS_COMM, F_CPU, TWI_SCL_HZ);
    comm_unit_init(&unit, &outputs, clock_now_ms());
    sei();

    for (;;) {
        uint32_t now_ms = clock_now_ms();
        hand_over_pc_bytes(now_ms);
        hand_over_bus_frames(now_ms);
        comm_unit_tick(&unit, now_ms);
    }
}
