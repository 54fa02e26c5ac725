# Tests of app/gamepad: the gamepads connected now, hot-plugged, named and
# read, with SDL's virtual joystick (tests/support/virtual_gamepad) as the
# gamepad. Built without SDL2, they check the reason the station gives and
# report the virtual-joystick tests as skipped.
if(RONNY_HAVE_SDL2)
  set(gamepad_test_libraries ronny_virtual_gamepad)
endif()
ronny_station_tests(gamepad SERIAL
  PARALLEL_SUITES Gamepads
  SOURCES gamepads_test.cpp
  LIBRARIES ronny::gamepad ${gamepad_test_libraries})
target_compile_definitions(gamepad_tests PRIVATE RONNY_TEST_HAVE_SDL2=$<BOOL:${RONNY_HAVE_SDL2}>)
