# Tests of app/teleop: which held input drives, what a Stop leaves of the
# inputs still held, and the 20 Hz rhythm counted on the event loop.
ronny_station_tests(teleop SERIAL
  SOURCES
    held_inputs_test.cpp
    command_pacer_test.cpp
  LIBRARIES ronny::teleop)
