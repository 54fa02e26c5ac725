/*
 * Golden vectors: frames written by hand from the 2015 message table
 * (2015 system sections 2.2 and 2.3), NOT derived from ronny_message_table.h.
 *
 * This is the one place in the tests that deliberately restates header bytes
 * and lengths literally: the tests compare them with the table (RONNY_HDR_*,
 * RONNY_LEN_*), the decoder and the encoders, so a wrong table row, a wrong
 * byte order or a wrong sign conversion shows up as a failing test.
 */
#ifndef RONNY_TESTS_GOLDEN_VECTORS_H
#define RONNY_TESTS_GOLDEN_VECTORS_H

#include <stddef.h>
#include <stdint.h>

#include "protocol/ronny_protocol.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Dialects a vector is valid in (bit mask). */
enum {
    GOLDEN_IN_STANDARD = 1,
    GOLDEN_IN_2015 = 2,
    GOLDEN_IN_BOTH = GOLDEN_IN_STANDARD | GOLDEN_IN_2015
};

typedef struct {
    ronny_msg_id id;      /* the table entry the bytes must decode to */
    unsigned dialects;    /* GOLDEN_IN_* */
    uint8_t length;       /* total frame length from the spec table */
    uint8_t bytes[RONNY_MAX_FRAME];
    ronny_message message; /* the fields the bytes mean */
    const char *json;      /* the `ronny decode` line for this frame at offset 0 */
} golden_vector;

extern const golden_vector golden_vectors[];
extern const size_t golden_vector_count;

#ifdef __cplusplus
}
#endif

#endif
