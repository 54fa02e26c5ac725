/* The calibration block in EEPROM: load, write; see calibration_block.h. */
#include "core/calibration/calibration_block.h"

#include "core/calibration/calibration_crc.h"

static uint8_t read_byte(const calibration_block *block, uint16_t offset)
{
    if (block->eeprom.read == 0) {
        return CALIBRATION_EEPROM_ERASED;
    }
    return block->eeprom.read(block->eeprom.context, (uint16_t)(CALIBRATION_BLOCK_ADDRESS + offset));
}

static void write_byte(calibration_block *block, uint16_t offset, uint8_t value)
{
    if (block->eeprom.write != 0) {
        block->eeprom.write(block->eeprom.context, (uint16_t)(CALIBRATION_BLOCK_ADDRESS + offset), value);
    }
}

static void use_defaults(calibration_block *block)
{
    uint8_t i;
    for (i = 0; i < block->layout->count; ++i) {
        block->values[i] = block->layout->defaults[i];
    }
}

void calibration_init(calibration_block *block, const calibration_layout *layout)
{
    static const calibration_eeprom no_eeprom = {0, 0, 0};
    block->layout = layout;
    block->eeprom = no_eeprom;
    block->status = RONNY_CALIBRATION_BLANK;
    block->version = CALIBRATION_EEPROM_ERASED;
    block->pending = 0;
    use_defaults(block);
}

void calibration_attach(calibration_block *block, const calibration_eeprom *eeprom)
{
    block->eeprom = *eeprom;
    calibration_load(block);
    if (block->status != RONNY_CALIBRATION_OK) {
        block->pending |= 1u; /* field 0: "blank/damaged, using defaults" */
    }
}

/* 1 when every byte of a block of this layout's length is erased. */
static int block_blank(const calibration_block *block)
{
    uint16_t offset;
    for (offset = 0; offset < CALIBRATION_BLOCK_BYTES(block->layout->count); ++offset) {
        if (read_byte(block, offset) != CALIBRATION_EEPROM_ERASED) {
            return 0;
        }
    }
    return 1;
}

/* Reads the stored values into `values` when the block checks; returns the
 * status (the values are only written for ok). */
static uint8_t read_stored(const calibration_block *block, int16_t *values)
{
    const uint8_t count = block->layout->count;
    uint8_t stored;
    uint16_t crc = CALIBRATION_CRC_INITIAL;
    uint16_t offset;
    uint16_t stored_crc;
    if (block_blank(block)) {
        return RONNY_CALIBRATION_BLANK;
    }
    if (read_byte(block, 0) != CALIBRATION_BLOCK_VERSION) {
        return RONNY_CALIBRATION_UNKNOWN_VERSION;
    }
    /* Fewer fields than this firmware knows: a block an older one wrote
     * (its fields keep their ids); the newer fields take their defaults. */
    stored = read_byte(block, 1);
    if (stored == 0 || stored > count) {
        return RONNY_CALIBRATION_DAMAGED;
    }
    for (offset = 0; offset < 2u + 2u * stored; ++offset) {
        crc = calibration_crc_add(crc, read_byte(block, offset));
    }
    stored_crc = (uint16_t)(((uint16_t)read_byte(block, offset) << 8) | read_byte(block, (uint16_t)(offset + 1u)));
    if (crc != stored_crc) {
        return RONNY_CALIBRATION_DAMAGED;
    }
    for (offset = 0; offset < count; ++offset) {
        values[offset] = block->layout->defaults[offset];
    }
    for (offset = 0; offset < stored; ++offset) {
        uint16_t raw = (uint16_t)(((uint16_t)read_byte(block, (uint16_t)(2u + 2u * offset)) << 8) |
                                  read_byte(block, (uint16_t)(3u + 2u * offset)));
        values[offset] = raw < 0x8000u ? (int16_t)raw : (int16_t)((int32_t)raw - 65536);
    }
    return RONNY_CALIBRATION_OK;
}

void calibration_load(calibration_block *block)
{
    block->version = read_byte(block, 0);
    block->status = read_stored(block, block->values);
    if (block->status != RONNY_CALIBRATION_OK) {
        use_defaults(block);
    }
}

/* Writes version, count, values and CRC. */
static void store(calibration_block *block, const int16_t *values)
{
    const uint8_t count = block->layout->count;
    uint16_t crc = CALIBRATION_CRC_INITIAL;
    uint16_t offset = 0;
    uint8_t i;
    uint8_t head[2];
    head[0] = CALIBRATION_BLOCK_VERSION;
    head[1] = count;
    for (i = 0; i < 2u; ++i) {
        crc = calibration_crc_add(crc, head[i]);
        write_byte(block, offset++, head[i]);
    }
    for (i = 0; i < count; ++i) {
        uint8_t high = (uint8_t)((uint16_t)values[i] >> 8);
        uint8_t low = (uint8_t)((uint16_t)values[i] & 0xFFu);
        crc = calibration_crc_add(calibration_crc_add(crc, high), low);
        write_byte(block, offset++, high);
        write_byte(block, offset++, low);
    }
    write_byte(block, offset++, (uint8_t)(crc >> 8));
    write_byte(block, offset, (uint8_t)(crc & 0xFFu));
}

static int acceptable(const calibration_block *block, uint8_t field, int16_t value)
{
    const calibration_range *range;
    if (field == RONNY_CALIBRATION_BLOCK_FIELD) {
        return value == 0;
    }
    if (field > block->layout->count) {
        return 0;
    }
    range = &block->layout->ranges[field - 1u];
    return value >= range->low && value <= range->high;
}

uint8_t calibration_write(calibration_block *block, uint8_t field, int16_t value)
{
    int16_t wanted[CALIBRATION_MAX_FIELDS];
    uint8_t i;
    if (!acceptable(block, field, value)) {
        return RONNY_CALIBRATION_REJECTED;
    }
    for (i = 0; i < block->layout->count; ++i) {
        wanted[i] = field == RONNY_CALIBRATION_BLOCK_FIELD ? block->layout->defaults[i] : block->values[i];
    }
    if (field != RONNY_CALIBRATION_BLOCK_FIELD) {
        wanted[field - 1u] = value;
    }
    store(block, wanted);
    calibration_load(block);
    if (block->status != RONNY_CALIBRATION_OK) {
        return RONNY_CALIBRATION_WRITE_FAILED;
    }
    for (i = 0; i < block->layout->count; ++i) {
        if (block->values[i] != wanted[i]) {
            return RONNY_CALIBRATION_WRITE_FAILED;
        }
    }
    return RONNY_CALIBRATION_OK;
}

int16_t calibration_value(const calibration_block *block, uint8_t field)
{
    if (field == RONNY_CALIBRATION_BLOCK_FIELD || field > block->layout->count) {
        return (int16_t)block->layout->count;
    }
    return block->values[field - 1u];
}
