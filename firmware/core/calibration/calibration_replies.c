/* Calibration read-backs to the PC; see calibration_replies.h. */
#include "core/calibration/calibration_replies.h"

#include "core/bus/bus_address.h"

/* Bit of a field's pending read-back. */
static uint32_t field_bit(uint8_t field)
{
    return (uint32_t)1u << field;
}

static int send_reply(const calibration_block *block, uint8_t field, uint8_t status,
                      const calibration_output *out)
{
    uint8_t frame[RONNY_MAX_FRAME];
    size_t length = block->layout->pack_reply(frame, sizeof frame, status, block->version, field,
                                              calibration_value(block, field));
    return length > 0 && out->bus_send != 0 &&
           out->bus_send(out->context, bus_address_for_header(frame[0]), frame, (uint8_t)length);
}

void calibration_request_all(calibration_block *block)
{
    block->pending = field_bit((uint8_t)(block->layout->count + 1u)) - 1u;
}

uint8_t calibration_handle_write(calibration_block *block, uint8_t field, int16_t value,
                                 const calibration_output *out)
{
    uint8_t status = calibration_write(block, field, value);
    uint8_t reported = field <= block->layout->count ? field : RONNY_CALIBRATION_BLOCK_FIELD;
    if (status == RONNY_CALIBRATION_OK && field == RONNY_CALIBRATION_BLOCK_FIELD) {
        calibration_request_all(block);
        block->pending &= ~field_bit(RONNY_CALIBRATION_BLOCK_FIELD);
    }
    if (!send_reply(block, reported, status, out)) {
        /* Late, with the block's status: the PC still learns what is stored. */
        block->pending |= field_bit(reported);
        return 1;
    }
    return 0;
}

uint8_t calibration_send_pending(calibration_block *block, const calibration_output *out)
{
    uint8_t field;
    for (field = 0; block->pending != 0 && field <= block->layout->count; ++field) {
        if ((block->pending & field_bit(field)) == 0) {
            continue;
        }
        if (!send_reply(block, field, block->status, out)) {
            return 1;
        }
        block->pending &= ~field_bit(field);
        return 0;
    }
    return 0;
}
