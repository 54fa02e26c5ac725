find_package(GTest REQUIRED)
include(GoogleTest)
# The tests' own headers are included by their path from the repository's
# root ("tests/support/event_loop.hpp"); the libraries' by folder from app/
# and firmware/, as everywhere.
include_directories(${PROJECT_SOURCE_DIR})
# tests/support/sanitized_build.hpp: a long test may do less of its work in
# a sanitizer build when the release-check build runs it whole.
if(RONNY_SANITIZE)
  add_compile_definitions(RONNY_SANITIZED_BUILD)
endif()

# The test folders mirror the source tree, with app/ left out: app/<folder>
# is tested in tests/<folder>, firmware/<path> in tests/firmware/<path>
# (tests/firmware/core/control for firmware/core/control), cmake/ and
# packaging/ in tests/cmake and tests/packaging. Three folders are kinds of
# tests, not sources: support (the helpers more than one folder uses, and
# only those), fuzz (one folder per libFuzzer target) and bench (benchmarks
# that print figures).
#
# A folder's ctest names start with the folder's path, its slashes as dots
# ("firmware.core.control.Drive.StopsAtTheWall"), and the folder's path so
# written is the tests' label (ctest -L firmware.core). A folder with more
# than one test executable adds the executable's part after it
# ("firmware.emu.mission.", "protocol.count16.").
#
# Tests write files under the build tree only: into their folder's build
# folder (ronny_test_output_folder) or a temporary folder, never into the
# current one.

# ronny_test_folder(<out>): the current folder's name for ctest, e.g.
# "firmware.core.control" in tests/firmware/core/control.
function(ronny_test_folder out)
  file(RELATIVE_PATH folder ${CMAKE_CURRENT_FUNCTION_LIST_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  string(REPLACE "/" "." name "${folder}")
  set(${out} ${name} PARENT_SCOPE)
endfunction()

# ronny_discover_tests(<executable> [PART <part>] [PROPERTIES <name> <value>...]
#                      [<other gtest_discover_tests options>...]): the
# GoogleTest tests of an executable of this folder, as ctest tests
# "<folder>[.<part>].<Suite>.<Test>" labelled <folder>.
function(ronny_discover_tests executable)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "PART" "PROPERTIES")
  ronny_test_folder(folder)
  set(prefix ${folder})
  if(arg_PART)
    string(APPEND prefix .${arg_PART})
  endif()
  gtest_discover_tests(${executable} TEST_PREFIX "${prefix}." DISCOVERY_TIMEOUT 60
                       ${arg_UNPARSED_ARGUMENTS} PROPERTIES LABELS ${folder} ${arg_PROPERTIES})
endfunction()

# ronny_add_test(<name> COMMAND ...): a ctest test of this folder,
# "<folder>.<name>" labelled <folder>; further arguments as for add_test().
function(ronny_add_test name)
  ronny_test_folder(folder)
  add_test(NAME ${folder}.${name} ${ARGN})
  set_tests_properties(${folder}.${name} PROPERTIES LABELS ${folder})
endfunction()

# ronny_test_output_folder(<target>): the folder of the build tree where the
# tests of <target> write their files (renders, logs), made at configure
# time and given to the code as RONNY_TEST_OUTPUT_DIR.
function(ronny_test_output_folder target)
  set(folder ${CMAKE_CURRENT_BINARY_DIR}/output)
  file(MAKE_DIRECTORY ${folder})
  target_compile_definitions(${target} PRIVATE RONNY_TEST_OUTPUT_DIR="${folder}")
endfunction()

add_subdirectory(support)
add_subdirectory(cmake)
add_subdirectory(protocol)
add_subdirectory(recording)
add_subdirectory(mission)
add_subdirectory(cli)
add_subdirectory(firmware)
add_subdirectory(pose)
add_subdirectory(runscore)
add_subdirectory(bringup)
add_subdirectory(report_page)
if(RONNY_BUILD_STATION)
  add_subdirectory(model)
  add_subdirectory(link)
  add_subdirectory(session)
  add_subdirectory(gamepad)
  add_subdirectory(teleop)
  add_subdirectory(widgets)
  add_subdirectory(station)
endif()
add_subdirectory(fuzz)
add_subdirectory(bench)
# The package made from a release build.
add_subdirectory(packaging)
