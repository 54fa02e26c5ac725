# The simulator (docs/architecture.md): the maze, the simulated world and the
# three units' real firmware cores on a simulated bus, advanced by one clock.
#
# ronny_sim_maze  maze model, files, checks, generation (no firmware needed;
#                 `ronny maze` uses only this)
# ronny_sim_world the world and the mission judge (no firmware runs in it; the
#                 score is the station's, ronny::mission_score)
# ronny_sim       the simulated robot: the cores on an I2C bus and UART, Simulation
#
# Their source lists are in sources.cmake (the fuzz targets compile them too).
include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
add_library(ronny_sim_maze STATIC ${RONNY_SIM_MAZE_SOURCES})
target_include_directories(ronny_sim_maze PUBLIC ${RONNY_FIRMWARE_INCLUDE_DIR})
ronny_warnings(ronny_sim_maze)

find_package(nlohmann_json 3.10 REQUIRED)
# ronny_sim_world: the physical world (body, motors, sensors, tape, package)
# of one robot profile (its file and the --robot argument), and the judge that scores a mission; it runs no firmware, so both the
# simulator below and the emulator (firmware/emu) step the very same world.
# The IR model is the corrected 2015 curve (ronny_ir_polynomial); the
# sensor core gives it only its tables' ranges and the odometry scales.
add_library(ronny_sim_world STATIC ${RONNY_SIM_WORLD_SOURCES})
target_link_libraries(ronny_sim_world
    PUBLIC ronny_sim_maze ronny_fw_sensor ronny_ir_polynomial ronny_protocol ronny::mission_score
    PRIVATE nlohmann_json::nlohmann_json)
ronny_warnings(ronny_sim_world)

# ronny_sim: the three firmware cores on a simulated bus and UART in that world.
add_library(ronny_sim STATIC ${RONNY_SIM_SOURCES})
target_link_libraries(ronny_sim
    PUBLIC ronny_sim_world ronny_fw_control ronny_fw_sensor ronny_fw_comm ronny_fw_calibration
           ronny_fw_bus ronny_protocol)
ronny_warnings(ronny_sim)
# The ground station links the simulator into a Qt program.
set_target_properties(ronny_sim_maze ronny_sim_world ronny_sim PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Release builds with gcc optimise the simulator and the cores it runs across
# files (cmake/RonnyLinkTimeOptimisation.cmake).
ronny_link_time_optimised(ronny_sim_maze ronny_sim_world ronny_sim ronny_fw_control ronny_fw_sensor
                          ronny_fw_comm ronny_fw_calibration ronny_fw_bus ronny_ir_polynomial)
add_library(ronny::sim_maze ALIAS ronny_sim_maze)
add_library(ronny::sim_world ALIAS ronny_sim_world)
add_library(ronny::sim ALIAS ronny_sim)
