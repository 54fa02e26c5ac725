#include "core/comm/sound_player.h"

#include "protocol/ronny_protocol.h"

void sound_player_init(sound_player *player)
{
    player->tune = 0;
    player->note = 0;
    player->in_tone = 0;
    player->ticks_left = 0;
}

/* Enters note `index` (its silence first); the end of the tune starts it
 * over or stops it. */
static void enter_note(sound_player *player, uint8_t index)
{
    const sound_note *note = &player->tune->notes[index];
    if (note->tone_ticks == 0u) {
        if (!player->tune->repeat || index == 0u) {
            sound_player_init(player);
            return;
        }
        index = 0;
        note = &player->tune->notes[0];
    }
    player->note = index;
    player->in_tone = note->silence_ticks == 0u;
    player->ticks_left = player->in_tone ? note->tone_ticks : note->silence_ticks;
}

int sound_player_command(sound_player *player, uint8_t value)
{
    const sound_tune *tune;
    if (value == RONNY_SOUND_STOP) {
        sound_player_init(player);
        return 1;
    }
    tune = sound_tune_of(value);
    if (tune == 0) {
        return 0;
    }
    player->tune = tune;
    enter_note(player, 0);
    return 1;
}

void sound_player_advance(sound_player *player, uint16_t ticks)
{
    while (player->tune != 0 && ticks > 0u) {
        if (ticks < player->ticks_left) {
            player->ticks_left = (uint16_t)(player->ticks_left - ticks);
            return;
        }
        ticks = (uint16_t)(ticks - player->ticks_left);
        if (!player->in_tone) {
            player->in_tone = 1;
            player->ticks_left = player->tune->notes[player->note].tone_ticks;
        } else {
            enter_note(player, (uint8_t)(player->note + 1u));
        }
    }
}

uint16_t sound_player_tone(const sound_player *player)
{
    if (player->tune == 0 || !player->in_tone) {
        return 0;
    }
    return player->tune->notes[player->note].tone_hz;
}
