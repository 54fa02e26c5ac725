# ronny-station: the Qt 6 ground station. ronny::station is the window
# that joins links, models and widgets, its command line and settings;
# tests and benchmarks link exactly the code the program runs.
set(CMAKE_AUTOMOC ON)
add_library(ronny_station STATIC
    station_settings.hpp station_settings.cpp
    main_window.hpp main_window.cpp
    command_line.hpp command_line.cpp
    bundled_maze.hpp bundled_maze.cpp)
add_library(ronny::station ALIAS ronny_station)
# The maze a new user sees first (resources/mazes, from the simulator), and
# where a build-tree run finds it before the program is installed.
set(RONNY_DEFAULT_MAZE_NAME "09-goal-far.txt")
set_source_files_properties(bundled_maze.cpp PROPERTIES COMPILE_DEFINITIONS
  "RONNY_DEFAULT_MAZE_NAME=\"${RONNY_DEFAULT_MAZE_NAME}\";RONNY_BUILD_TREE_MAZE_DIR=\"${PROJECT_SOURCE_DIR}/resources/mazes\"")
target_include_directories(ronny_station PUBLIC ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(ronny_station PUBLIC ronny::widgets ronny::link ronny::model ronny::version
                                           Qt6::Widgets)
ronny_warnings(ronny_station)

add_executable(ronny-station main.cpp)
target_link_libraries(ronny-station PRIVATE ronny::station)
ronny_warnings(ronny-station)
install(TARGETS ronny-station RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
                      BUNDLE DESTINATION .)
