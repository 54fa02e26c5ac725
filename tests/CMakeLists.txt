find_package(GTest REQUIRED)
include(GoogleTest)

# The test folders mirror the source tree.
add_subdirectory(protocol)
add_subdirectory(recording)
add_subdirectory(cli)
add_subdirectory(firmware)
add_subdirectory(sim)
add_subdirectory(station)
add_subdirectory(fuzz)
add_subdirectory(bench)
add_subdirectory(packaging)
