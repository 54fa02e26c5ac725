# Helpers shared by the tests of the station's folders (model, link,
# widgets, station) and its benchmark: the Qt event loop, robot frames,
# timed events, a pseudo-terminal pair, model snapshots, scripted sessions.
# ronny_qt_test_main: the GoogleTest main of the Qt tests (one QApplication,
# offscreen).
find_package(Qt6 REQUIRED COMPONENTS Test)
add_library(ronny_station_test_support STATIC
    event_loop.hpp event_loop.cpp
    robot_frames.hpp robot_frames.cpp
    timed_events.hpp timed_events.cpp
    pty_pair.hpp pty_pair.cpp
    stable_port_name.hpp
    model_snapshot.hpp model_snapshot.cpp
    sensor_samples.hpp sensor_samples.cpp
    exploring_session.hpp exploring_session.cpp
    session_files.hpp session_files.cpp
    log_cells.hpp
    long_session.hpp long_session.cpp
    scanned_replay.hpp scanned_replay.cpp)
target_include_directories(ronny_station_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ronny_station_test_support PUBLIC ronny::link ronny::model ronny::recording
                                                        Qt6::Test GTest::gtest)
ronny_warnings(ronny_station_test_support)

add_library(ronny_qt_test_main STATIC qt_test_main.cpp)
target_link_libraries(ronny_qt_test_main PUBLIC Qt6::Widgets GTest::gtest)
ronny_warnings(ronny_qt_test_main)

# ronny_station_tests(<folder> SOURCES <files...> LIBRARIES <libraries...>
#                     [SERIAL]): the test executable <folder>_tests of one
# station folder, its tests named "<folder>.<Suite>.<Test>", on Qt's
# offscreen platform. SERIAL runs them one at a time: tests that time 20 Hz
# streams or drive real pseudo-terminals must not compete for the CPU.
function(ronny_station_tests folder)
  cmake_parse_arguments(PARSE_ARGV 1 arg "SERIAL" "" "SOURCES;LIBRARIES")
  add_executable(${folder}_tests ${arg_SOURCES})
  target_link_libraries(${folder}_tests PRIVATE ${arg_LIBRARIES} ronny_station_test_support ronny_qt_test_main)
  ronny_warnings(${folder}_tests)
  set(properties ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 240)
  if(arg_SERIAL)
    list(APPEND properties RUN_SERIAL TRUE)
  endif()
  gtest_discover_tests(${folder}_tests TEST_PREFIX "${folder}." DISCOVERY_TIMEOUT 60
                       PROPERTIES ${properties})
endfunction()
