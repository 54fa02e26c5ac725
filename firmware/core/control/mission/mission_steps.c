/* Building blocks shared by the mission states; see mission_steps.h. */
#include "core/control/mission/mission_steps.h"

#define DEGREES_PER_QUARTER_TURN 90

void control_steps_face(control_unit *unit, control_direction direction)
{
    control_mission *mission = &unit->mission;
    int32_t turns = control_quarter_turns((control_direction)mission->heading, direction);
    mission->heading = (uint8_t)direction;
    control_motion_rotate_to(&unit->motion, &unit->drive,
                             unit->motion.heading_deg + turns * DEGREES_PER_QUARTER_TURN);
}

static void restart_regulator_if_standing(control_unit *unit)
{
    if (unit->drive.current_speed == 0u) {
        /* Standing (after a turn): no derivative across the pause. */
        control_regulator_restart(&unit->regulator);
    }
}

void control_steps_drive_square(control_unit *unit, int stop_at_end, uint8_t cruise_pwm)
{
    restart_regulator_if_standing(unit);
    control_motion_square(&unit->motion, &unit->drive, stop_at_end, cruise_pwm);
}

void control_steps_turn_phase(control_unit *unit, control_direction direction)
{
    unit->mission.phase = CONTROL_PHASE_TURNING;
    control_steps_face(unit, direction);
}

void control_steps_drive_phase(control_unit *unit, int stop_at_end, uint8_t cruise_pwm)
{
    unit->mission.phase = CONTROL_PHASE_DRIVING;
    control_steps_drive_square(unit, stop_at_end, cruise_pwm);
}

void control_steps_drive_into_arc_phase(control_unit *unit, uint8_t cruise_pwm)
{
    unit->mission.phase = CONTROL_PHASE_DRIVING;
    restart_regulator_if_standing(unit);
    control_motion_square_into_arc(&unit->motion, &unit->drive, cruise_pwm);
}

void control_steps_arc_phase(control_unit *unit, control_direction direction)
{
    control_mission *mission = &unit->mission;
    int clockwise = direction == control_turn_right((control_direction)mission->heading);
    mission->phase = CONTROL_PHASE_TURNING;
    mission->heading = (uint8_t)direction;
    control_motion_arc(&unit->motion, &unit->drive, clockwise);
}

void control_steps_advance(control_unit *unit)
{
    control_mission *mission = &unit->mission;
    mission->position = control_step(mission->position, (control_direction)mission->heading);
    control_report_position(&unit->reporter, mission->position);
}

static int side_wall(const control_unit *unit, uint8_t first, uint8_t second)
{
    return unit->sensors_mm[first] <= CONTROL_SIDE_WALL_MM &&
           unit->sensors_mm[second] <= CONTROL_SIDE_WALL_MM;
}

static void observe(control_unit *unit, control_direction direction, int wall)
{
    control_coordinate at = control_step(unit->mission.position, direction);
    if (wall && control_map_mark_wall(&unit->map, at)) {
        control_report_wall(&unit->reporter, at);
    }
}

void control_steps_map_here(control_unit *unit)
{
    control_mission *mission = &unit->mission;
    control_direction heading = (control_direction)mission->heading;
    if (control_map_mark_drivable(&unit->map, mission->position)) {
        control_report_drivable(&unit->reporter, mission->position);
    }
    uint16_t front = control_motion_front_now(&unit->motion);
    observe(unit, heading, front != RONNY_IR_ABOVE_RANGE && front < CONTROL_FRONT_WALL_MM);
    observe(unit, control_turn_left(heading),
            side_wall(unit, RONNY_IR_LEFT_REAR, RONNY_IR_LEFT_FRONT));
    observe(unit, control_turn_right(heading),
            side_wall(unit, RONNY_IR_RIGHT_FRONT, RONNY_IR_RIGHT_REAR));
}

int control_steps_open(const control_unit *unit, control_direction direction)
{
    control_coordinate at = control_step(unit->mission.position, direction);
    return control_map_get(&unit->map, at) != CONTROL_CELL_WALL;
}

void control_steps_claw(control_unit *unit, uint16_t pulse_us)
{
    unit->claw_pulse_us = pulse_us;
    if (unit->io.set_claw) {
        unit->io.set_claw(unit->context, pulse_us);
    }
}
