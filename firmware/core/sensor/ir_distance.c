#include "core/sensor/ir_distance.h"

ir_model ir_model_of_sensor(ronny_ir_sensor sensor)
{
    return sensor == RONNY_IR_FRONT ? IR_MODEL_LONG : IR_MODEL_SHORT;
}

uint16_t ir_distance_mm(ir_model model, uint16_t adc)
{
    const uint16_t *table = model == IR_MODEL_LONG ? ir_table_long : ir_table_short;
    if (adc < ir_first_adc(model)) {
        return RONNY_IR_ABOVE_RANGE;
    }
    if (adc > ir_last_adc(model)) {
        return RONNY_IR_BELOW_RANGE;
    }
    return ronny_flash_read_u16(&table[adc - ir_first_adc(model)]);
}
