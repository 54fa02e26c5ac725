/*
 * The start button as the core sees it: one raw reading of the pin each
 * 2 ms tick from the first tick after init, debounced (control_debounce.h,
 * 20 ms), and a press is the moment the debounced level becomes pressed.
 *
 * The rule for a team at the track: a press starts the mission whenever it
 * comes. The button counts as released before power-on, so a button held
 * while the robot is switched on, or pressed while the units are still
 * booting, is a press 20 ms after the first tick, exactly like a press
 * later on. (The rule before counted the level at init as the idle one and
 * started only on a released-to-pressed change: a person who pressed early
 * saw a robot that did nothing, with no sign why, and the run's clock went
 * on.) One press starts at most one mission: a press while a mission runs,
 * or in manual mode, is used up, and the next start needs the button
 * released and pressed again (a button still held when a mission ends or
 * the switch goes to autonomous starts nothing).
 *
 * The price: with the pressed level set the wrong way round
 * (the calibration's start_pressed_level, docs/bring-up.md step 1) the idle button
 * reads as held and the robot starts at power-on in autonomous mode. That
 * is a fact of one robot, checked once on the stand; bring-up.md has the
 * first power-on made on the stand with the switch on manual.
 */
#ifndef CONTROL_START_WATCH_H
#define CONTROL_START_WATCH_H

#include <stdint.h>

#include "core/control/control_debounce.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    control_debounce button; /* level 1: pressed */
} control_start_watch;

/* The button as released, whatever it reads at power-on. */
void control_start_watch_init(control_start_watch *watch);

/* One raw reading (1 pressed). Returns 1 when it completes a press. */
uint8_t control_start_watch_poll(control_start_watch *watch, uint8_t pressed);

#ifdef __cplusplus
}
#endif

#endif /* CONTROL_START_WATCH_H */
