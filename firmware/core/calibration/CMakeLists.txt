# Host build of the calibration block: ronny_fw_calibration (C99), for the
# control and sensor cores, the tests and the simulator.
include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
# The EEPROM in memory is the host's: the chip has its own (firmware/avr).
add_library(ronny_fw_calibration STATIC ${RONNY_FW_CALIBRATION_SOURCES} ${RONNY_FW_CALIBRATION_HOST_SOURCES})
add_library(ronny::fw_calibration ALIAS ronny_fw_calibration)
target_include_directories(ronny_fw_calibration PUBLIC ${RONNY_FIRMWARE_INCLUDE_DIR})
target_link_libraries(ronny_fw_calibration PUBLIC ronny_fw_bus ronny_protocol)
set_target_properties(ronny_fw_calibration PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
ronny_warnings(ronny_fw_calibration)
