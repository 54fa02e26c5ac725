/*
 * The floor reflectance (tape) sensor. The analog comparator compares the
 * sensor's voltage with a reference made by a heavily low-pass filtered PWM
 * signal; the sensor's voltage rises over dark tape, so the comparator
 * reports "above reference" on tape (seed 5.2.4).
 *
 * Calibration (PC message 0xD0) sets the reference halfway between the
 * sensor's current voltage and full scale (5 V); the new duty byte is
 * reported to the PC as 0x70.
 */
#ifndef RONNY_REFLECTANCE_H
#define RONNY_REFLECTANCE_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Full scale of the PWM duty (8-bit timer: 255 = always high = 5 V). */
#define REFLECTANCE_DUTY_FULL 255u
/* Full scale of the 10-bit ADC that reads the sensor's voltage. */
#define REFLECTANCE_ADC_FULL 1023u
/* Reference before any calibration: what a calibration on a perfectly
 * white floor (0 V) would set, i.e. half scale. */
#define REFLECTANCE_DEFAULT_DUTY 128u
/* A new tape edge is not reported within this time of the last one: the
 * comparator can chatter while the sensor crosses the edge of a strip.
 * 100 ms is 100 mm at the robot's top speed, well below a square. */
#define REFLECTANCE_HOLDOFF_MS 100u

typedef struct {
    uint8_t reference_duty; /* current PWM duty of the reference */
    uint16_t last_adc;      /* latest sensor reading (10-bit) */
    uint8_t on_tape;        /* last comparator level: 1 = above reference */
    uint8_t reported;       /* 1 once a tape edge was reported */
    uint32_t last_report_ms;
} reflectance;

void reflectance_init(reflectance *refl);

/* Duty that puts the reference halfway between an ADC reading and full
 * scale: round((adc * 255 / 1023 + 255) / 2). Readings above full scale are
 * taken as full scale. */
uint8_t reflectance_reference_for(uint16_t adc);

/* Records the sensor's latest ADC reading (used by the next calibration). */
void reflectance_sample(reflectance *refl, uint16_t adc);

/* Sets the reference from the latest reading and returns the new duty. */
uint8_t reflectance_calibrate(reflectance *refl);

/* The comparator's level changed or was read (1 = sensor above the
 * reference = on tape). Returns 1 when this is a tape edge to report: a
 * change from off tape to on tape, not within REFLECTANCE_HOLDOFF_MS of the
 * last reported edge. */
int reflectance_comparator(reflectance *refl, uint8_t above_reference, uint32_t now_ms);

#ifdef __cplusplus
}
#endif

#endif /* RONNY_REFLECTANCE_H */
