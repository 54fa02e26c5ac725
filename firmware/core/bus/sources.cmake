# The bus layer's sources, shared by the host library (CMakeLists.txt here)
# and the AVR images (firmware/avr): the very same files on both.
set(RONNY_FW_BUS_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/bus_address.c
    ${CMAKE_CURRENT_LIST_DIR}/bus_queue.c
    ${CMAKE_CURRENT_LIST_DIR}/bus_transmit.c
    ${CMAKE_CURRENT_LIST_DIR}/byte_ring.c)
