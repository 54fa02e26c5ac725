/*
 * The claw servo (seed 5.1.6): a standard hobby servo driven with a pulse
 * every 20 ms; the pulse width sets the position. The widths hold and
 * release an empty drink carton (the package).
 */
#ifndef CONTROL_CLAW_H
#define CONTROL_CLAW_H

#define CONTROL_CLAW_OPEN_PULSE_US 1900u
#define CONTROL_CLAW_CLOSED_PULSE_US 1150u
#define CONTROL_CLAW_PERIOD_US 20000u

/* How long the servo needs to reach a position. */
#define CONTROL_CLAW_MOVE_MS 400u

#endif /* CONTROL_CLAW_H */
