# Host build of the comm core: ronny_fw_comm (C99).
include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
add_library(ronny_fw_comm STATIC ${RONNY_FW_COMM_SOURCES})
add_library(ronny::fw_comm ALIAS ronny_fw_comm)
target_include_directories(ronny_fw_comm PUBLIC ${RONNY_FIRMWARE_INCLUDE_DIR})
target_link_libraries(ronny_fw_comm PUBLIC ronny_fw_bus ronny_protocol)
set_target_properties(ronny_fw_comm PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
ronny_warnings(ronny_fw_comm)
