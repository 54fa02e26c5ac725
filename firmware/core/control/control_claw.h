/*
 * The claw servo (seed 5.1.6), as the 2015 board drives it: PD7 / OC2A,
 * Timer2 phase-correct PWM at clk/128, so one pulse every 3.264 ms whose
 * width is 12.8 us per count of OCR2A. 2015 used OCR2A 75 (960 us) for open
 * and 130 (1664 us) for closed: the open pulse is the shorter one. Until the
 * claw is first commanded it gets no pulse at all (OCR2A 0).
 */
#ifndef CONTROL_CLAW_H
#define CONTROL_CLAW_H

#define CONTROL_CLAW_OPEN_PULSE_US 960u
#define CONTROL_CLAW_CLOSED_PULSE_US 1664u
/* No pulse: the servo is not driven (power-on, until the first command). */
#define CONTROL_CLAW_NO_PULSE 0u
#define CONTROL_CLAW_PERIOD_US 3264u

/* How long the servo needs to reach a position. */
#define CONTROL_CLAW_MOVE_MS 400u

#endif /* CONTROL_CLAW_H */
