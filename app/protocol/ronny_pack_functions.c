/* One pack function per message, generated from the table. Each fills a
 * ronny_message from its parameters and hands it to ronny_pack. */
#include <string.h>

#include "protocol/ronny_protocol.h"

#define RONNY_FILL_NONE
#define RONNY_FILL_COORDINATES \
    m.u.coordinates.x = x;     \
    m.u.coordinates.y = y;
#define RONNY_FILL_DISTANCES memcpy(m.u.distances_mm, distances_mm, sizeof m.u.distances_mm);
#define RONNY_FILL_ODOMETRY               \
    m.u.odometry.distance_mm = distance_mm; \
    m.u.odometry.rotation_deg = rotation_deg;
#define RONNY_FILL_DISTANCE_ONLY m.u.odometry.distance_mm = distance_mm;
#define RONNY_FILL_BYTE m.u.value = value;
#define RONNY_FILL_SIGNED_BYTE m.u.signed_value = value;
#define RONNY_FILL_BUS_ERROR m.u.bus_header = bus_header;
#define RONNY_FILL_REGULATOR            \
    m.u.regulator.kp_byte = kp_byte;    \
    m.u.regulator.kd_byte = kd_byte;    \
    m.u.regulator.trim = trim;
#define RONNY_FILL_BUS_HEALTH                              \
    m.u.bus_health.arbitration_lost = arbitration_lost;    \
    m.u.bus_health.retries = retries;                      \
    m.u.bus_health.dropped_frames = dropped_frames;        \
    m.u.bus_health.uart_overruns = uart_overruns;
#define RONNY_FILL_MISSION_PHASE      \
    m.u.mission_phase.phase = phase;  \
    m.u.mission_phase.x = x;          \
    m.u.mission_phase.y = y;
#define RONNY_FILL_CALIBRATION_WRITE      \
    m.u.calibration_write.field = field;  \
    m.u.calibration_write.value = value;
#define RONNY_FILL_CALIBRATION            \
    m.u.calibration.status = status;      \
    m.u.calibration.version = version;    \
    m.u.calibration.field = field;        \
    m.u.calibration.value = value;

#define RONNY_X_PACK_DEF(ident, fn, header, name, from, to, payload, cast)          \
    size_t ronny_pack_##fn(uint8_t *buf, size_t cap RONNY_PARAMS_##payload) \
    {                                                                           \
        ronny_message m;                                                        \
        memset(&m, 0, sizeof m);                                                \
        m.id = RONNY_MSG_##ident;                                               \
        RONNY_FILL_##payload                                                    \
        return ronny_pack(&m, buf, cap);                                        \
    }
RONNY_MESSAGES_ALL(RONNY_X_PACK_DEF)
#undef RONNY_X_PACK_DEF
