/*
 * The comm unit's buzzer, as the 2015 communication unit played it: the
 * control unit sends play_sound (0xD1) with a tune number (0..9, three
 * defined) or RONNY_SOUND_STOP. A tune is a list of notes, each a silence
 * and then a tone, counted in note ticks (the 2015 note clock: about 1 kHz,
 * 200 beats a minute with a quarter note of 300 ticks); a note with no tone
 * length ends it. The mission plays the siren (1) from the grab until the
 * drop, and the fanfare (2) at the end.
 *
 * The player only says which tone sounds now (0 = silence); the hardware
 * layer makes it (firmware/avr/comm: Timer1 on PD5, the note ticks from
 * Timer3).
 */
#ifndef RONNY_SOUND_PLAYER_H
#define RONNY_SOUND_PLAYER_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define SOUND_QUARTER_TICKS 300u /* 200 beats a minute at about 1000 ticks a second */

typedef struct {
    uint16_t silence_ticks; /* before the tone */
    uint16_t tone_hz;
    uint16_t tone_ticks;    /* 0: the end of the tune */
} sound_note;

typedef struct {
    const sound_note *notes;
    uint8_t repeat; /* 1: starts over at the end until stopped */
} sound_tune;

/* The tune of a play_sound value, or NULL for an empty slot. */
const sound_tune *sound_tune_of(uint8_t number);

typedef struct {
    const sound_tune *tune; /* NULL: silent */
    uint8_t note;           /* index in tune->notes */
    uint8_t in_tone;        /* 0: in the note's silence, 1: in its tone */
    uint16_t ticks_left;    /* of the current part */
} sound_player;

void sound_player_init(sound_player *player);

/* A play_sound value: starts a tune from its beginning, stops on
 * RONNY_SOUND_STOP; an empty slot changes nothing. Returns 1 when it was a
 * known value. */
int sound_player_command(sound_player *player, uint8_t value);

/* Moves the tune on by note ticks. */
void sound_player_advance(sound_player *player, uint16_t ticks);

/* The tone that sounds now in Hz; 0 for silence. */
uint16_t sound_player_tone(const sound_player *player);

#ifdef __cplusplus
}
#endif

#endif /* RONNY_SOUND_PLAYER_H */
