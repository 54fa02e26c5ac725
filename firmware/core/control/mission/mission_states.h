/*
 * The mission's state table: the one list of states. The state enum
 * (control_mission_state, mission.h), the names for logs and the
 * dispatcher's calls (mission.c) are generated from it (X-macros, in the
 * style of the protocol's message table), so a state is added in one place.
 *
 * Columns of each entry:
 *   IDENT  C identifier of the enum: CONTROL_MISSION_<IDENT>; the rows'
 *          order gives the values (IDLE = 0), the order of a mission
 *   NAME   the name for logs and traces ("search")
 *   ENTER  called once when the state is entered (phase 0, motion.done 0)
 *   TICK   called every 2 ms while the state is current
 *   TAPE   called when the sensor unit reports tape (0x42)
 *
 * A handler never calls another state's handler: it changes state by
 * control_mission_request() (mission_handlers.h) and returns; the
 * dispatcher then enters the requested state. The handlers are declared in
 * mission_handlers.h and defined one state per file (<state>_state.c).
 */
#ifndef CONTROL_MISSION_STATES_H
#define CONTROL_MISSION_STATES_H

#define CONTROL_MISSION_STATES(X)                                                         \
    /* Waiting for the start button. */                                                   \
    X(IDLE, "idle", control_stand_still_enter, control_stand_still_tick,                  \
      control_mission_ignore_tape)                                                        \
    X(ENTER_MAZE, "enter_maze", control_enter_maze_enter, control_enter_maze_tick,        \
      control_enter_maze_tape)                                                            \
    X(SEARCH, "search", control_search_enter, control_search_tick, control_search_tape)   \
    X(NAVIGATE, "navigate", control_navigate_enter, control_navigate_tick,                \
      control_navigate_tape)                                                              \
    X(RETURN, "return", control_return_enter, control_return_tick,                        \
      control_mission_ignore_tape)                                                        \
    X(GRAB_PACKAGE, "grab_package", control_grab_package_enter, control_grab_package_tick, \
      control_mission_ignore_tape)                                                        \
    X(DROP_PACKAGE, "drop_package", control_drop_package_enter, control_drop_package_tick, \
      control_mission_ignore_tape)                                                        \
    X(END, "end", control_end_enter, control_end_tick, control_mission_ignore_tape)       \
    /* Stopped in the start area. */                                                      \
    X(DONE, "done", control_stand_still_enter, control_stand_still_tick,                  \
      control_mission_ignore_tape)                                                        \
    /* Stopped where it was: stalled, or against a wall (mission.abort_reason). */        \
    X(ABORTED, "aborted", control_stand_still_enter, control_stand_still_tick,            \
      control_mission_ignore_tape)

#endif /* CONTROL_MISSION_STATES_H */
