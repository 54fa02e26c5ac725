#include "core/sensor/ir_filter.h"

#include <string.h>

void ir_filter_init(ir_filter *filter)
{
    memset(filter, 0, sizeof *filter);
}

void ir_filter_add(ir_filter *filter, const uint16_t sample[RONNY_IR_COUNT],
                   uint16_t mean[RONNY_IR_COUNT])
{
    unsigned i;
    for (i = 0; i < RONNY_IR_COUNT; i++) {
        uint32_t before = filter->primed ? filter->previous[i] : sample[i];
        /* Half up: the mean of 100 and 101 is 101. 32 bits: no overflow. */
        mean[i] = (uint16_t)((before + sample[i] + 1u) / 2u);
        filter->previous[i] = sample[i];
    }
    filter->primed = 1;
}
