# Host build of the sensor core: ronny_fw_sensor (C99), plus the build-time
# generator of the IR lookup tables.
include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)

# The IR polynomials, in double precision: used by the generator, the tests
# that check the tables and the simulator's IR model (never by the chip).
add_library(ronny_ir_polynomial STATIC ${RONNY_FW_SENSOR_POLYNOMIAL_SOURCES})
add_library(ronny::ir_polynomial ALIAS ronny_ir_polynomial)
target_include_directories(ronny_ir_polynomial PUBLIC ${RONNY_FIRMWARE_INCLUDE_DIR})
target_link_libraries(ronny_ir_polynomial PUBLIC ronny_protocol m)
set_target_properties(ronny_ir_polynomial PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
ronny_warnings(ronny_ir_polynomial)

add_executable(ronny_ir_table_generator ${RONNY_FW_SENSOR_GENERATOR_SOURCES})
target_link_libraries(ronny_ir_table_generator PRIVATE ronny_ir_polynomial m)
set_target_properties(ronny_ir_table_generator PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
ronny_warnings(ronny_ir_table_generator)

# The generated tables: one file for the host library and the AVR image.
set(RONNY_IR_TABLES_C ${CMAKE_CURRENT_BINARY_DIR}/generated/ir_tables.c
    CACHE INTERNAL "IR lookup tables generated from the 2015 IR polynomials")
add_custom_command(
  OUTPUT ${RONNY_IR_TABLES_C}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/generated
  COMMAND ronny_ir_table_generator ${RONNY_IR_TABLES_C}
  DEPENDS ronny_ir_table_generator
  COMMENT "Generating the IR lookup tables from the 2015 IR polynomials"
  VERBATIM)
add_custom_target(ronny_ir_tables DEPENDS ${RONNY_IR_TABLES_C})

add_library(ronny_fw_sensor STATIC ${RONNY_FW_SENSOR_SOURCES} ${RONNY_IR_TABLES_C})
add_library(ronny::fw_sensor ALIAS ronny_fw_sensor)
target_include_directories(ronny_fw_sensor PUBLIC ${RONNY_FIRMWARE_INCLUDE_DIR})
target_link_libraries(ronny_fw_sensor PUBLIC ronny_fw_calibration ronny_fw_bus ronny_protocol)
set_target_properties(ronny_fw_sensor PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
ronny_warnings(ronny_fw_sensor)
