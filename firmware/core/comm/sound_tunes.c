/*
 * The three tunes of the 2015 communication unit's ten slots, at the
 * pitches it really played (its note constants are named one octave above
 * what they sound: "A4" gives 220 Hz).
 */
#include "core/comm/sound_player.h"
#include "protocol/ronny_protocol.h"

#define QUARTER SOUND_QUARTER_TICKS
#define EIGHTH (SOUND_QUARTER_TICKS / 2u)

/* Two short beeps. */
static const sound_note ready_notes[] = {
    {0, 880, EIGHTH},
    {EIGHTH, 880, EIGHTH},
    {0, 0, 0},
};

/* The two-tone siren, Bb and F, until stopped. */
static const sound_note siren_notes[] = {
    {0, 932, QUARTER},
    {0, 698, QUARTER},
    {0, 0, 0},
};

/* A rising fanfare. */
static const sound_note fanfare_notes[] = {
    {0, 392, EIGHTH},
    {0, 523, EIGHTH},
    {0, 659, EIGHTH},
    {0, 784, QUARTER},
    {EIGHTH, 659, EIGHTH},
    {0, 784, 2u * QUARTER},
    {0, 0, 0},
};

static const sound_tune tunes[] = {
    {ready_notes, 0},
    {siren_notes, 1},
    {fanfare_notes, 0},
};

const sound_tune *sound_tune_of(uint8_t number)
{
    return number < sizeof tunes / sizeof tunes[0] ? &tunes[number] : 0;
}
