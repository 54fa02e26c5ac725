#include "core/sensor/adc_rounds.h"

void adc_rounds_init(adc_rounds *rounds, const adc_round_port *port)
{
    rounds->port = *port;
    rounds->in_flight = 0;
    rounds->started = 0;
    rounds->taken = 0;
}

int adc_rounds_pass(adc_rounds *rounds, sensor_unit *unit, uint32_t now_ms)
{
    sensor_samples samples;
    int handed = 0;
    if (rounds->in_flight && rounds->port.take(rounds->port.context, &samples)) {
        rounds->in_flight = 0;
        rounds->taken++;
        sensor_unit_samples(unit, &samples, now_ms);
        handed = 1;
    }
    if (!rounds->in_flight && sensor_unit_samples_due(unit, now_ms)) {
        rounds->in_flight = 1;
        rounds->started++;
        rounds->port.start(rounds->port.context);
    }
    return handed;
}
