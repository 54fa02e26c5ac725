/*
 * The reported IR value is the mean of the last two samples of a sensor
 * (2015 system section 7.1). The mean is taken of the ADC values, rounded half up, and
 * converted afterwards, so an out-of-range marker (0 / 65535) is never
 * averaged with a distance.
 */
#ifndef RONNY_IR_FILTER_H
#define RONNY_IR_FILTER_H

#include <stdint.h>

#include "protocol/ronny_protocol.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    uint16_t previous[RONNY_IR_COUNT]; /* the last sample of each sensor */
    uint8_t primed;                    /* 1 once previous[] holds a sample */
} ir_filter;

void ir_filter_init(ir_filter *filter);

/* Adds one sample per sensor and writes the mean of it and the sample
 * before to mean[]. The very first sample is its own mean. */
void ir_filter_add(ir_filter *filter, const uint16_t sample[RONNY_IR_COUNT],
                   uint16_t mean[RONNY_IR_COUNT]);

#ifdef __cplusplus
}
#endif

#endif /* RONNY_IR_FILTER_H */
