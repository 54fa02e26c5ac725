# ronny::gamepad: the gamepads connected to this computer, hot-plugged, and
# what the chosen one holds (gamepad_reading.hpp), through SDL2's
# game-controller API. SDL2 is optional: without it the library is built
# with gamepads_without_sdl.cpp, the station runs and its Drive menu says
# why there are no gamepads. What a reading may drive is app/teleop's.
set(CMAKE_AUTOMOC ON)
# 2.0.14 is the first with virtual joysticks, which the tests plug in. A
# build without gamepads: -DCMAKE_DISABLE_FIND_PACKAGE_SDL2=ON.
find_package(SDL2 2.0.14 CONFIG QUIET)
if(SDL2_FOUND AND TARGET SDL2::SDL2)
  set(RONNY_GAMEPAD_BACKEND gamepads_sdl.cpp)
  set(RONNY_HAVE_SDL2 ON CACHE INTERNAL "SDL2 (2.0.14 or later, with virtual joysticks) was found")
  message(STATUS "Gamepads: SDL2 ${SDL2_VERSION}")
else()
  set(RONNY_GAMEPAD_BACKEND gamepads_without_sdl.cpp)
  set(RONNY_HAVE_SDL2 OFF CACHE INTERNAL "SDL2 (2.0.14 or later, with virtual joysticks) was found")
  message(STATUS "Gamepads: SDL2 2.0.14 or later not found (libsdl2-dev); the station is built without gamepads")
endif()
ronny_app_library(gamepad
    gamepad_reading.hpp
    gamepad_buttons.hpp gamepad_buttons.cpp
    gamepads.hpp gamepads.cpp ${RONNY_GAMEPAD_BACKEND})
target_link_libraries(ronny_gamepad PUBLIC Qt6::Core)
if(RONNY_HAVE_SDL2)
  target_link_libraries(ronny_gamepad PRIVATE SDL2::SDL2)
endif()
