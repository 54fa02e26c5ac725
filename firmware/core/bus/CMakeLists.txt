# Host build of the bus layer: ronny_fw_bus (C99), for the tests, the other
# cores and the simulator.
include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
add_library(ronny_fw_bus STATIC ${RONNY_FW_BUS_SOURCES})
add_library(ronny::fw_bus ALIAS ronny_fw_bus)
target_include_directories(ronny_fw_bus PUBLIC ${RONNY_FIRMWARE_INCLUDE_DIR})
target_link_libraries(ronny_fw_bus PUBLIC ronny_protocol)
set_target_properties(ronny_fw_bus PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
ronny_warnings(ronny_fw_bus)
