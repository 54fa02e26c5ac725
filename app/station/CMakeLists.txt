# ronny-station: the Qt 6 ground station (issue 5).
#
# Two libraries hold the station's parts so tests and benchmarks link exactly
# the code the program runs:
#   ronny_station_core  links, models (QtCore + QtSerialPort, no widgets)
#   ronny_station_ui    widgets and the main window (QtWidgets)
if(NOT RONNY_BUILD_STATION)
  return()
endif()

find_package(Qt6 6.2 REQUIRED COMPONENTS Core Gui Widgets SerialPort)
set(CMAKE_AUTOMOC ON)

set(app_dir ${PROJECT_SOURCE_DIR}/app)

# The one version number (project(VERSION) in the top-level CMakeLists.txt).
configure_file(station_version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/station_version.hpp @ONLY)

add_library(ronny_station_core STATIC
  ${app_dir}/model/map_model.hpp ${app_dir}/model/map_model.cpp
  ${app_dir}/model/map_window.hpp ${app_dir}/model/map_window.cpp
  ${app_dir}/model/robot_state.hpp ${app_dir}/model/robot_state.cpp
  ${app_dir}/model/ir_sensors.hpp ${app_dir}/model/ir_sensors.cpp
  ${app_dir}/model/link_stats.hpp ${app_dir}/model/link_stats.cpp
  ${app_dir}/model/station_models.hpp ${app_dir}/model/station_models.cpp
  ${app_dir}/model/sensor_history.hpp ${app_dir}/model/sensor_history.cpp
  ${app_dir}/link/decoded_batch.hpp ${app_dir}/link/decoded_batch.cpp
  ${app_dir}/link/link_state.hpp ${app_dir}/link/link_state.cpp
  ${app_dir}/link/link.hpp ${app_dir}/link/link.cpp
  ${app_dir}/link/link_worker.hpp ${app_dir}/link/link_worker.cpp
  ${app_dir}/link/threaded_link.hpp ${app_dir}/link/threaded_link.cpp
  ${app_dir}/link/serial_worker.hpp ${app_dir}/link/serial_worker.cpp
  ${app_dir}/link/serial_link.hpp ${app_dir}/link/serial_link.cpp
  ${app_dir}/link/serial_error_advice.hpp ${app_dir}/link/serial_error_advice.cpp
  ${app_dir}/link/reconnect_backoff.hpp ${app_dir}/link/reconnect_backoff.cpp
  ${app_dir}/link/commands.hpp ${app_dir}/link/commands.cpp
  ${app_dir}/link/port_watcher.hpp ${app_dir}/link/port_watcher.cpp
  ${app_dir}/link/monotonic_clock.hpp
  ${app_dir}/link/session_recorder.hpp ${app_dir}/link/session_recorder.cpp
  ${app_dir}/link/replay_timeline.hpp ${app_dir}/link/replay_timeline.cpp
  ${app_dir}/link/replay_link.hpp ${app_dir}/link/replay_link.cpp
)
target_include_directories(ronny_station_core PUBLIC ${app_dir} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(ronny_station_core PUBLIC ronny_protocol_cpp ronny_protocol ronny_recording Qt6::Core Qt6::SerialPort)
ronny_warnings(ronny_station_core)

# The in-process simulated robot, when the simulator (issue 4) is in the tree.
if(TARGET ronny_sim)
  target_sources(ronny_station_core PRIVATE
    ${app_dir}/link/sim_worker.hpp ${app_dir}/link/sim_worker.cpp
    ${app_dir}/link/sim_link.hpp ${app_dir}/link/sim_link.cpp)
  target_link_libraries(ronny_station_core PUBLIC ronny_sim)
  target_compile_definitions(ronny_station_core PUBLIC RONNY_STATION_HAS_SIM=1)
endif()

add_library(ronny_station_ui STATIC
  ${app_dir}/widgets/map_view.hpp ${app_dir}/widgets/map_view.cpp
  ${app_dir}/widgets/map_panel.hpp ${app_dir}/widgets/map_panel.cpp
  ${app_dir}/widgets/robot_drawing.hpp ${app_dir}/widgets/robot_drawing.cpp
  ${app_dir}/widgets/sensor_panel.hpp ${app_dir}/widgets/sensor_panel.cpp
  ${app_dir}/widgets/teleop_controller.hpp ${app_dir}/widgets/teleop_controller.cpp
  ${app_dir}/widgets/teleop_pad.hpp ${app_dir}/widgets/teleop_pad.cpp
  ${app_dir}/widgets/tuning_input.hpp ${app_dir}/widgets/tuning_input.cpp
  ${app_dir}/widgets/tuning_field.hpp ${app_dir}/widgets/tuning_field.cpp
  ${app_dir}/widgets/tuning_panel.hpp ${app_dir}/widgets/tuning_panel.cpp
  ${app_dir}/widgets/connection_bar.hpp ${app_dir}/widgets/connection_bar.cpp
  ${app_dir}/widgets/link_status_bar.hpp ${app_dir}/widgets/link_status_bar.cpp
  ${app_dir}/widgets/sim_controls.hpp ${app_dir}/widgets/sim_controls.cpp
  ${app_dir}/widgets/replay_controls.hpp ${app_dir}/widgets/replay_controls.cpp
  ${app_dir}/widgets/sensor_plot.hpp ${app_dir}/widgets/sensor_plot.cpp
  ${app_dir}/widgets/sensor_plot_panel.hpp ${app_dir}/widgets/sensor_plot_panel.cpp
  ${app_dir}/model/protocol_log.hpp ${app_dir}/model/protocol_log.cpp
  ${app_dir}/widgets/session_list.hpp ${app_dir}/widgets/session_list.cpp
  ${app_dir}/widgets/protocol_inspector.hpp ${app_dir}/widgets/protocol_inspector.cpp
  ${app_dir}/widgets/about_dialog.hpp ${app_dir}/widgets/about_dialog.cpp
  station_settings.hpp station_settings.cpp
  main_window.hpp main_window.cpp
  command_line.hpp command_line.cpp
  bundled_maze.hpp bundled_maze.cpp
)
# The maze a new user sees first (resources/mazes, from the simulator), and
# where a build-tree run finds it before the program is installed.
set(RONNY_DEFAULT_MAZE_NAME "09-goal-far.txt")
set_source_files_properties(bundled_maze.cpp PROPERTIES COMPILE_DEFINITIONS
  "RONNY_DEFAULT_MAZE_NAME=\"${RONNY_DEFAULT_MAZE_NAME}\";RONNY_BUILD_TREE_MAZE_DIR=\"${PROJECT_SOURCE_DIR}/resources/mazes\"")
target_include_directories(ronny_station_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ronny_station_ui PUBLIC ronny_station_core Qt6::Gui Qt6::Widgets)
ronny_warnings(ronny_station_ui)

add_executable(ronny-station main.cpp)
target_link_libraries(ronny-station PRIVATE ronny_station_ui)
ronny_warnings(ronny-station)
install(TARGETS ronny-station RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
                      BUNDLE DESTINATION .)
