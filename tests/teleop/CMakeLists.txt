# Tests of app/teleop: which held input drives, what a Stop leaves of the
# inputs still held, the 20 Hz rhythm counted on the event loop, the stick's
# commands and the gamepad's dead-man rule.
ronny_station_tests(teleop SERIAL
  PARALLEL_SUITES GamepadDriver HeldInputs StickCommand
  SOURCES
    held_inputs_test.cpp
    command_pacer_test.cpp
    stick_command_test.cpp
    gamepad_driver_test.cpp
  LIBRARIES ronny::teleop)
