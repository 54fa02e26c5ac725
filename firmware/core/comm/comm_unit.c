#include "core/comm/comm_unit.h"

#include <string.h>

#include "core/bus/bus_address.h"

void comm_unit_init(comm_unit *unit, const comm_unit_outputs *outputs, uint32_t now_ms)
{
    memset(unit, 0, sizeof *unit);
    unit->out = *outputs;
    pc_frame_reader_init(&unit->reader);
    sensor_decimator_init(&unit->sensors);
    odometry_summer_init(&unit->odometry);
    sound_player_init(&unit->sound);
    unit->next_health_ms = now_ms + COMM_BUS_HEALTH_PERIOD_MS;
}

/* Tells the buzzer when the tone changed. */
static void update_tone(comm_unit *unit)
{
    uint16_t tone = sound_player_tone(&unit->sound);
    if (tone != unit->tone_hz) {
        unit->tone_hz = tone;
        if (unit->out.set_tone != 0) {
            unit->out.set_tone(unit->out.context, tone);
        }
    }
}

/* Hands a frame to the UART; length 0 means packing failed. */
static int to_pc(comm_unit *unit, const uint8_t *frame, size_t length)
{
    if (length > 0 && unit->out.uart_write != 0 &&
        unit->out.uart_write(unit->out.context, frame, (uint8_t)length)) {
        unit->counters.to_pc++;
        return 1;
    }
    unit->counters.uart_overflows++;
    return 0;
}

static void to_bus(comm_unit *unit, const uint8_t *frame, uint8_t length)
{
    uint8_t address = bus_address_for_header(frame[0]);
    if (unit->out.bus_send != 0 && address != BUS_ADDRESS_NONE &&
        unit->out.bus_send(unit->out.context, address, frame, length)) {
        unit->counters.to_bus++;
    } else {
        unit->counters.bus_send_failures++;
    }
}

void comm_unit_uart_byte(comm_unit *unit, uint8_t byte, uint32_t now_ms)
{
    if (pc_frame_reader_byte(&unit->reader, byte, now_ms)) {
        to_bus(unit, unit->reader.frame, unit->reader.length);
    }
}

static void relay_odometry_if_due(comm_unit *unit, uint32_t now_ms)
{
    uint8_t frame[RONNY_LEN_ODOMETRY];
    int8_t distance_mm;
    int8_t rotation_deg;
    if (!odometry_summer_due(&unit->odometry, now_ms)) {
        return;
    }
    odometry_summer_take(&unit->odometry, now_ms, &distance_mm, &rotation_deg);
    if (!to_pc(unit, frame, ronny_pack_odometry(frame, sizeof frame, distance_mm, rotation_deg))) {
        odometry_summer_give_back(&unit->odometry, distance_mm, rotation_deg);
    }
}

static void relay_sensor_readings(comm_unit *unit, const ronny_message *readings)
{
    uint8_t frame[RONNY_LEN_SENSOR_RELAY];
    if (sensor_decimator_take(&unit->sensors)) {
        to_pc(unit, frame,
              ronny_pack_sensor_relay(frame, sizeof frame, readings->u.distances_mm));
    }
}

/* Messages passed to the PC byte for byte: everything addressed to the PC,
 * and the tape mark (a broadcast the PC also wants to see). */
static int relayed_as_is(ronny_msg_id id)
{
    ronny_module sender;
    ronny_module receiver;
    return ronny_route(id, &sender, &receiver) &&
           (receiver == RONNY_MODULE_PC || id == RONNY_MSG_TAPE_FOUND);
}

void comm_unit_bus_frame(comm_unit *unit, const uint8_t *frame, uint8_t length, uint32_t now_ms)
{
    ronny_message message;
    if (frame == 0 || !ronny_unpack(RONNY_DIALECT_STANDARD, frame, length, &message)) {
        unit->counters.bus_ignored++;
        return;
    }
    if (message.id == RONNY_MSG_SENSOR_READINGS) {
        relay_sensor_readings(unit, &message);
    } else if (message.id == RONNY_MSG_ODOMETRY) {
        odometry_summer_add(&unit->odometry, message.u.odometry.distance_mm,
                            message.u.odometry.rotation_deg);
        relay_odometry_if_due(unit, now_ms);
    } else if (message.id == RONNY_MSG_PLAY_SOUND) {
        if (sound_player_command(&unit->sound, message.u.value)) {
            unit->counters.sounds++;
        } else {
            unit->counters.bus_ignored++;
        }
        update_tone(unit);
    } else if (relayed_as_is((ronny_msg_id)message.id)) {
        to_pc(unit, frame, length);
    } else {
        unit->counters.bus_ignored++;
    }
}

/* A 32-bit count on a 16-bit wire field: it wraps, the PC takes differences. */
static uint16_t low16(uint32_t count)
{
    return (uint16_t)(count & 0xFFFFu);
}

static void report_bus_health(comm_unit *unit)
{
    uint8_t frame[RONNY_LEN_BUS_HEALTH];
    comm_link_counters link;
    memset(&link, 0, sizeof link);
    if (unit->out.read_link_counters != 0) {
        unit->out.read_link_counters(unit->out.context, &link);
    }
    /* Frames lost in this unit too: for the PC but refused by the UART, or
     * from the bus and not understood. */
    uint32_t dropped = link.frames_lost + unit->counters.uart_overflows + unit->counters.bus_ignored;
    to_pc(unit, frame,
          ronny_pack_bus_health(frame, sizeof frame, low16(link.arbitration_lost),
                                low16(link.retries), low16(dropped), low16(link.uart_bytes_lost)));
}

void comm_unit_tick(comm_unit *unit, uint32_t now_ms)
{
    pc_frame_reader_expire(&unit->reader, now_ms);
    relay_odometry_if_due(unit, now_ms);
    if ((int32_t)(now_ms - unit->next_health_ms) >= 0) {
        unit->next_health_ms += COMM_BUS_HEALTH_PERIOD_MS;
        if ((int32_t)(now_ms - unit->next_health_ms) >= 0) {
            unit->next_health_ms = now_ms + COMM_BUS_HEALTH_PERIOD_MS; /* after a long pause */
        }
        report_bus_health(unit);
    }
}

void comm_unit_note_ticks(comm_unit *unit, uint16_t ticks)
{
    sound_player_advance(&unit->sound, ticks);
    update_tone(unit);
}

uint32_t comm_unit_pc_bytes_dropped(const comm_unit *unit)
{
    return unit->reader.counters.bytes_dropped;
}
