# ronny::teleop: the rules of manual driving that hold whatever drives (the
# keys, the on-screen pad, a gamepad): which held input drives, what a Stop
# makes the inputs still held, and the 20 Hz rhythm of the drive commands.
# QtCore only; the widgets feed it the keys and the pad, the station the
# gamepad's readings (app/gamepad) through the dead-man rule.
set(CMAKE_AUTOMOC ON)
ronny_app_library(teleop
    drive_input.hpp
    held_inputs.hpp held_inputs.cpp
    command_pacer.hpp command_pacer.cpp
    stick_command.hpp stick_command.cpp
    gamepad_driver.hpp gamepad_driver.cpp)
target_link_libraries(ronny_teleop PUBLIC ronny::session ronny::gamepad Qt6::Core)
