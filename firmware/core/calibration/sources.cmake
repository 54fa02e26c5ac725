# The calibration block's sources (EEPROM layout, CRC, read-backs), shared by
# the host library (CMakeLists.txt here) and the AVR images of the control
# and the sensor unit (firmware/avr links them into ronny_avr_common; the
# comm unit's image leaves them out at link time).
set(RONNY_FW_CALIBRATION_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/calibration_crc.c
    ${CMAKE_CURRENT_LIST_DIR}/calibration_block.c
    ${CMAKE_CURRENT_LIST_DIR}/calibration_replies.c)
# The host's EEPROM in memory, for the host library (and the fuzz targets);
# the chip has its own (firmware/avr).
set(RONNY_FW_CALIBRATION_HOST_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/calibration_memory.c)
