# Host build of the control core: ronny_fw_control (C99), for the tests and
# the simulator. The AVR image (firmware/avr/control) compiles the same
# files through sources.cmake.
include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
add_library(ronny_fw_control STATIC ${RONNY_FW_CONTROL_SOURCES})
add_library(ronny::fw_control ALIAS ronny_fw_control)
target_include_directories(ronny_fw_control PUBLIC ${RONNY_FIRMWARE_INCLUDE_DIR})
target_link_libraries(ronny_fw_control PUBLIC ronny_fw_calibration ronny_fw_bus ronny_protocol)
set_target_properties(ronny_fw_control PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
ronny_warnings(ronny_fw_control)
