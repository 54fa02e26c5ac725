#include "reflectance.h"

void reflectance_init(reflectance *refl)
{
    refl->reference_duty = REFLECTANCE_DEFAULT_DUTY;
    refl->last_adc = 0;
    refl->on_tape = 0;
    refl->reported = 0;
    refl->last_report_ms = 0;
}

uint8_t reflectance_reference_for(uint16_t adc)
{
    uint32_t reading = adc > REFLECTANCE_ADC_FULL ? REFLECTANCE_ADC_FULL : adc;
    /* (reading/1023*255 + 255) / 2 in duty steps, rounded half up, in
     * integers: (reading*255 + 1023*255 + 1023) / (2*1023). */
    uint32_t full = REFLECTANCE_ADC_FULL;
    uint32_t duty = (reading * REFLECTANCE_DUTY_FULL + full * REFLECTANCE_DUTY_FULL + full) /
                    (2u * full);
    return (uint8_t)duty;
}

void reflectance_sample(reflectance *refl, uint16_t adc)
{
    refl->last_adc = adc;
}

uint8_t reflectance_calibrate(reflectance *refl)
{
    refl->reference_duty = reflectance_reference_for(refl->last_adc);
    return refl->reference_duty;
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
