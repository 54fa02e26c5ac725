/*
 * Return (2015 system section 4.1): from the goal back to the start so
 * that the way home is known to be the shortest.
 *
 * At the goal: the optimistic estimate (home_optimistic: unexplored squares
 * counted drivable) is compared with the known way (to_destination through
 * explored squares). Equal: navigate the known way. Otherwise the robot
 * follows the optimistic plan one square at a time. In every square it maps
 * what it sees and estimates again from the goal. While the plan it follows
 * stays free of walls it keeps it. When a wall blocks it, the new estimate
 * from the goal becomes the plan and, unless the robot already stands on
 * it, the robot backs up the way it came (toward the goal) until it does.
 * Every square on the final plan has then been driven, so the known way
 * home equals the optimistic bound: it is the shortest.
 */
#include "core/control/mission/mission_handlers.h"
#include "core/control/mission/mission_steps.h"

/* 1 while no square of the plan is known as wall. */
static int plan_clear(const control_unit *unit)
{
    const control_mission *mission = &unit->mission;
    control_coordinate at = mission->goal;
    for (uint8_t i = 0; i < mission->plan.length; ++i) {
        at = control_step(at, control_route_step(&mission->plan, i));
        if (control_map_get(&unit->map, at) == CONTROL_CELL_WALL) {
            return 0;
        }
    }
    return 1;
}

static void go_home_known_way(control_unit *unit)
{
    control_mission *mission = &unit->mission;
    if (!control_flood_fill_to_destination(&unit->flood, &unit->map, mission->position,
                                           control_map_start(), &mission->route)) {
        control_mission_request(unit, CONTROL_MISSION_END);
        return;
    }
    control_mission_navigate(unit, CONTROL_MISSION_GRAB_PACKAGE);
}

/* Re-estimates from the goal when the plan got blocked. Returns 0 when
 * there is no optimistic way home at all. */
static int replan(control_unit *unit)
{
    control_mission *mission = &unit->mission;
    if (plan_clear(unit)) {
        return 1;
    }
    return control_flood_fill_home_optimistic(&unit->flood, &unit->map, mission->goal,
                                              &mission->plan);
}

static void move(control_unit *unit, control_direction direction, int stop_at_end)
{
    if (direction != (control_direction)unit->mission.heading) {
        control_steps_turn_phase(unit, direction);
        return;
    }
    control_steps_drive_phase(unit, stop_at_end, CONTROL_SPEED_CRUISE);
}

/* At a square's centre, mapped: the next square of the way home. */
static void decide(control_unit *unit)
{
    control_mission *mission = &unit->mission;
    if (control_same_coordinate(mission->position, control_map_start())) {
        control_mission_request(unit, CONTROL_MISSION_GRAB_PACKAGE);
        return;
    }
    if (!replan(unit)) {
        go_home_known_way(unit);
        return;
    }
    int16_t index = control_route_index_of(&mission->plan, mission->goal, mission->position);
    if (index >= 0 && index < mission->plan.length) {
        control_direction direction = control_route_step(&mission->plan, (uint8_t)index);
        uint8_t after = (uint8_t)(index + 1);
        int turn_next = after >= mission->plan.length ||
                        control_route_step(&mission->plan, after) != direction;
        mission->backing_up = 0;
        if (!control_route_append(&mission->trail, direction)) {
            go_home_known_way(unit);
            return;
        }
        move(unit, direction, turn_next);
        return;
    }
    if (mission->trail.length == 0u) {
        go_home_known_way(unit);
        return;
    }
    mission->backing_up = 1;
    move(unit, control_opposite(control_route_pop(&mission->trail)), 1);
}

void control_return_enter(control_unit *unit, uint32_t now_ms)
{
    (void)now_ms;
    control_mission *mission = &unit->mission;
    control_route_clear(&mission->trail);
    mission->backing_up = 0;
    if (!control_flood_fill_home_optimistic(&unit->flood, &unit->map, mission->position,
                                            &mission->plan)) {
        go_home_known_way(unit);
        return;
    }
    if (control_flood_fill_to_destination(&unit->flood, &unit->map, mission->position,
                                          control_map_start(), &mission->route) &&
        mission->route.length == mission->plan.length) {
        control_mission_navigate(unit, CONTROL_MISSION_GRAB_PACKAGE);
        return;
    }
    decide(unit);
}

void control_return_tick(control_unit *unit, uint32_t now_ms)
{
    (void)now_ms;
    control_mission *mission = &unit->mission;
    if (!control_steps_motion_finished(unit)) {
        return;
    }
    if (mission->phase == CONTROL_PHASE_TURNING) {
        control_coordinate next =
            control_step(mission->position, (control_direction)mission->heading);
        int16_t index = control_route_index_of(&mission->plan, mission->goal, next);
        int straight_on = !mission->backing_up && index > 0 && index < mission->plan.length &&
                          control_route_step(&mission->plan, (uint8_t)index) ==
                              (control_direction)mission->heading;
        control_steps_drive_phase(unit, !straight_on, CONTROL_SPEED_CRUISE);
        return;
    }
    if (!unit->motion.advanced) {
        /* A wall right ahead: still in this square; undo the step's trail
         * entry and decide again with the wall mapped. */
        if (mission->backing_up) {
            control_route_append(&mission->trail, control_opposite((control_direction)mission->heading));
        } else {
            control_route_pop(&mission->trail);
        }
        control_steps_map_here(unit);
        decide(unit);
        return;
    }
    control_steps_advance(unit);
    control_steps_map_here(unit);
    decide(unit);
}
