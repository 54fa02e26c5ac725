find_package(GTest REQUIRED)
include(GoogleTest)

# The test folders mirror the source tree: tests/<folder> tests app/<folder>
# (or firmware/<folder>); each builds one executable <folder>_tests whose
# files are <thing>_test.cpp, and its ctest names start with "<folder>.".
# Benchmarks are in tests/bench, fuzz targets in tests/fuzz/<target>.
add_subdirectory(protocol)
add_subdirectory(recording)
add_subdirectory(mission)
add_subdirectory(cli)
add_subdirectory(firmware)
add_subdirectory(sim)
if(RONNY_BUILD_STATION)
  add_subdirectory(support)
  add_subdirectory(model)
  add_subdirectory(link)
  add_subdirectory(widgets)
  add_subdirectory(station)
endif()
add_subdirectory(emu)
add_subdirectory(fuzz)
add_subdirectory(bench)
# The release builds (tests/release) and the package made from one.
set(RONNY_RELEASE_BUILD_DIR ${PROJECT_BINARY_DIR}/release-builds)
add_subdirectory(release)
add_subdirectory(packaging)
