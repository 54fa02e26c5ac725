# Tests of the emulator (firmware/emu): the bus model against the
# datasheet's status codes, the image checks and crash reports, and the
# project's real images measured on the emulated pins, in whole missions
# and with the ground station on the emulated robot's pseudo-terminal.
if(NOT TARGET ronny_emu_bus)
  return()
endif()

add_executable(emu_bus_tests
    twi_test_bench.cpp
    twi_bus_test.cpp)
target_link_libraries(emu_bus_tests PRIVATE ronny_emu_bus GTest::gtest_main)
ronny_warnings(emu_bus_tests)
ronny_discover_tests(emu_bus_tests PART bus)

if(NOT TARGET ronny_emu)
  return()
endif()

# ---- small images of the tests' own: crashes and a wrong device ----------------
set(RONNY_EMU_TEST_IMAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/images)
file(MAKE_DIRECTORY ${RONNY_EMU_TEST_IMAGE_DIR})
set(ronny_emu_test_images)
foreach(spec "crash_bad_jump:atmega1284p" "crash_sleep:atmega1284p" "crash_stack_overflow:atmega1284p" "crash_null_call:atmega1284p"
             "sleep_timer:atmega1284p" "idle_poll:atmega1284p" "idle_poll_timer:atmega1284p" "idle:atmega328p"
             "eeprom_window:atmega1284p")
  string(REPLACE ":" ";" parts ${spec})
  list(GET parts 0 name)
  list(GET parts 1 mcu)
  set(source ${CMAKE_CURRENT_SOURCE_DIR}/images/${name}.c)
  set(image ${RONNY_EMU_TEST_IMAGE_DIR}/${name}_${mcu}.elf)
  add_custom_command(OUTPUT ${image}
    COMMAND ${RONNY_AVR_GCC} -mmcu=${mcu} -DF_CPU=20000000UL -Os -Wall -Wextra -Werror -I${PROJECT_SOURCE_DIR} -o ${image} ${source}
    DEPENDS ${source}
    COMMENT "Test image ${name} for the ${mcu}"
    VERBATIM)
  list(APPEND ronny_emu_test_images ${image})
endforeach()
add_custom_target(ronny_emu_test_images DEPENDS ${ronny_emu_test_images})

find_file(RONNY_AVR_IO_HEADER avr/iom1284p.h PATHS /usr/lib/avr/include /usr/avr/include NO_DEFAULT_PATH)

set(RONNY_EMU_TEST_DEFINITIONS
    RONNY_EMU_PROGRAM="$<TARGET_FILE:ronny-emu>"
    RONNY_CLI_PROGRAM="$<TARGET_FILE:ronny>"
    RONNY_EMU_IMAGE_DIR="${PROJECT_BINARY_DIR}/firmware/avr"
    RONNY_EMU_TEST_IMAGE_DIR="${RONNY_EMU_TEST_IMAGE_DIR}"
    RONNY_EMU_MAZE_DIR="${PROJECT_SOURCE_DIR}/resources/mazes"
    RONNY_EMU_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/work")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/work)

# Quick tests: the images, the crash reports, the register map.
add_executable(emu_chip_tests
    image_test.cpp
    hostile_image_test.cpp
    emu_arguments_test.cpp
    crash_test.cpp
    sleep_test.cpp
    idle_loop_test.cpp
    register_map_test.cpp
    eeprom_window_test.cpp
    emu_test_support.cpp)
target_link_libraries(emu_chip_tests PRIVATE ronny_emu ronny_emu_leak_suppressions ronny_test_process GTest::gtest_main)
target_compile_definitions(emu_chip_tests PRIVATE ${RONNY_EMU_TEST_DEFINITIONS}
    RONNY_AVR_IO_HEADER="${RONNY_AVR_IO_HEADER}")
add_dependencies(emu_chip_tests ronny_emu_test_images ronny-emu ronny ronny_avr_images ronny_bundled_robots)
ronny_warnings(emu_chip_tests)
ronny_discover_tests(emu_chip_tests PART chip)

# The project's images measured on the emulated pins (a few emulated
# seconds each).
add_executable(emu_board_tests
    board_measure_test.cpp
    start_button_test.cpp
    robot_wiring_test.cpp
    eeprom_test.cpp
    emu_test_support.cpp)
target_link_libraries(emu_board_tests PRIVATE ronny_emu ronny_emu_leak_suppressions GTest::gtest_main)
target_compile_definitions(emu_board_tests PRIVATE ${RONNY_EMU_TEST_DEFINITIONS})
add_dependencies(emu_board_tests ronny_avr_images)
ronny_warnings(emu_board_tests)
ronny_discover_tests(emu_board_tests PART board PROPERTIES TIMEOUT 300)

# Whole missions (a minute of wall time each or more, so each in its own
# process: ctest runs them side by side).
find_package(nlohmann_json 3.10 REQUIRED)
add_executable(emu_mission_tests
    mission_test.cpp
    calibrated_mission_test.cpp
    pty_start_test.cpp
    report_agreement.cpp
    report_agreement_test.cpp
    emu_test_support.cpp)
target_link_libraries(emu_mission_tests PRIVATE ronny_emu ronny_emu_leak_suppressions ronny_test_process
                                                ronny_test_maze_files ronny_test_robot_calibration nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(emu_mission_tests PRIVATE ${RONNY_EMU_TEST_DEFINITIONS}
                                                     RONNY_EMU_ROBOT_DIR="${PROJECT_SOURCE_DIR}/resources/robots")
add_dependencies(emu_mission_tests ronny-emu ronny ronny_avr_images)
ronny_warnings(emu_mission_tests)
ronny_discover_tests(emu_mission_tests PART mission PROPERTIES TIMEOUT 900)

# The ground station on the emulated robot's pseudo-terminal (offscreen).
if(RONNY_BUILD_STATION)
  add_executable(emu_station_tests station_e2e_test.cpp)
  target_link_libraries(emu_station_tests PRIVATE ronny::station ronny_station_test_support ronny_qt_test_main
                                                  ronny_test_process nlohmann_json::nlohmann_json)
  target_compile_definitions(emu_station_tests PRIVATE ${RONNY_EMU_TEST_DEFINITIONS})
  add_dependencies(emu_station_tests ronny-emu ronny ronny_avr_images)
  ronny_warnings(emu_station_tests)
  ronny_discover_tests(emu_station_tests PART station
                       PROPERTIES TIMEOUT 300 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endif()
