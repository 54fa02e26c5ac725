# The sensor unit's image: 20 MHz.
if(NOT RONNY_IR_TABLES_C)
  message(FATAL_ERROR "the sensor image needs the generated IR tables: pass "
                      "-DRONNY_IR_TABLES_C=<host build>/firmware/core/sensor/generated/ir_tables.c")
endif()
include(${RONNY_FIRMWARE_DIR}/core/sensor/sources.cmake)
ronny_avr_image(sensor 20000000
  main.c
  ${RONNY_AVR_COMMON_DIR}/clock.c
  sensor_adc.c
  sensor_inputs.c
  ${RONNY_FW_SENSOR_SOURCES}
  ${RONNY_IR_TABLES_C})
