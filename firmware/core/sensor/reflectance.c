#include "core/sensor/reflectance.h"

void reflectance_init(reflectance *refl)
{
    refl->reference_duty = REFLECTANCE_DEFAULT_DUTY;
    refl->threshold_256 = REFLECTANCE_THRESHOLD_256;
    refl->calibrated = 0;
    refl->last_adc = 0;
    refl->on_tape = 0;
    refl->reported = 0;
    refl->last_report_ms = 0;
}

uint8_t reflectance_reading(uint16_t adc)
{
    return (uint8_t)((adc > REFLECTANCE_ADC_FULL ? REFLECTANCE_ADC_FULL : adc) >> 2);
}

uint8_t reflectance_reference_for(uint8_t reading, uint8_t threshold_256)
{
    return (uint8_t)(reading + ((REFLECTANCE_DUTY_FULL - reading) * (unsigned)threshold_256) / 256u);
}

void reflectance_sample(reflectance *refl, uint16_t adc)
{
    refl->last_adc = adc;
}

uint8_t reflectance_calibrate(reflectance *refl)
{
    uint8_t reading = reflectance_reading(refl->last_adc);
    refl->reference_duty = reflectance_reference_for(reading, refl->threshold_256);
    refl->calibrated = 1;
    return reading;
}

int reflectance_comparator(reflectance *refl, uint8_t above_reference, uint32_t now_ms)
{
    int entered = above_reference && !refl->on_tape;
    refl->on_tape = above_reference ? 1u : 0u;
    if (!entered) {
        return 0;
    }
    /* Unsigned difference: correct across a wrap of now_ms. */
    if (refl->reported && (uint32_t)(now_ms - refl->last_report_ms) < REFLECTANCE_HOLDOFF_MS) {
        return 0;
    }
    refl->reported = 1;
    refl->last_report_ms = now_ms;
    return 1;
}
