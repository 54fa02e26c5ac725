/*
 * The floor reflectance (tape) sensor. The analog comparator compares the
 * sensor's voltage with a reference made by a heavily low-pass filtered PWM
 * signal; the sensor's voltage rises over dark tape, so the comparator
 * reports "above reference" on tape (2015 system section 7.3).
 *
 * Calibration, as the 2015 sensor unit did it: one 8-bit reading v of the
 * floor (the top 8 bits of the 10-bit ADC value; 2015 read ADCH of a
 * left-adjusted conversion) sets the reference PWM to v + floor((255 - v)/2),
 * halfway between the floor and 5 V. The share of the way, 128/256, is the
 * default of the calibration's tape_threshold (sensor_calibration.h):
 * v + floor((255 - v) * t / 256). It runs once at power-on (with the
 * first ADC round) and on every 0xD0; only 0xD0 is answered, with 0x70
 * carrying v.
 */
#ifndef RONNY_REFLECTANCE_H
#define RONNY_REFLECTANCE_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Full scale of the PWM duty byte and of the 10-bit ADC. */
#define REFLECTANCE_DUTY_FULL 255u
#define REFLECTANCE_ADC_FULL 1023u
/* Where the reference sits between the floor and 5 V, in 1/256: halfway. */
#define REFLECTANCE_THRESHOLD_256 128u
/* Reference until the power-on calibration: half scale. */
#define REFLECTANCE_DEFAULT_DUTY 128u
/* A new tape edge is not reported within this time of the last one: the
 * comparator can chatter while the sensor crosses the edge of a strip.
 * 100 ms is 100 mm at the robot's top speed, well below a square. */
#define REFLECTANCE_HOLDOFF_MS 100u

typedef struct {
    uint8_t reference_duty; /* current PWM duty of the reference */
    uint8_t threshold_256;  /* REFLECTANCE_THRESHOLD_256 or calibrated */
    uint8_t calibrated;     /* 1 once a reading set the reference */
    uint16_t last_adc;      /* latest sensor reading (10-bit) */
    uint8_t on_tape;        /* last comparator level: 1 = above reference */
    uint8_t reported;       /* 1 once a tape edge was reported */
    uint32_t last_report_ms;
} reflectance;

void reflectance_init(reflectance *refl);

/* The 8-bit reading of a 10-bit ADC value (values above 10 bits count as
 * full scale). */
uint8_t reflectance_reading(uint16_t adc);

/* Duty that puts the reference the threshold's share of the way from a
 * reading to full scale: v + floor((255 - v) * threshold / 256). */
uint8_t reflectance_reference_for(uint8_t reading, uint8_t threshold_256);

/* Records the sensor's latest ADC reading (used by the next calibration). */
void reflectance_sample(reflectance *refl, uint16_t adc);

/* Sets the reference from the latest reading; returns that 8-bit reading
 * (what 0x70 reports). */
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
