# Checks that read-only tables of an AVR image live in flash, not in RAM.
#
#   cmake -DAVR_OBJDUMP=<avr-objdump> -DELF=<image.elf> -DSYMBOLS=a,b
#         -P avr_in_flash.cmake
#
# A symbol passes when the ELF defines it in .text (program memory, where
# PROGMEM data ends up in a linked image) or, in an object file, in a
# .progmem section; in .data, .rodata or .bss it would take RAM.
foreach(required AVR_OBJDUMP ELF SYMBOLS)
  if(NOT DEFINED ${required})
    message(FATAL_ERROR "avr_in_flash.cmake: -D${required}=... is required")
  endif()
endforeach()
if(NOT EXISTS ${ELF})
  message(FATAL_ERROR "${ELF} is missing (not built?)")
endif()
string(REPLACE "," ";" SYMBOLS "${SYMBOLS}")
execute_process(COMMAND ${AVR_OBJDUMP} -t ${ELF} OUTPUT_VARIABLE table RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "avr-objdump failed on ${ELF}")
endif()
set(failures "")
foreach(symbol IN LISTS SYMBOLS)
  if(table MATCHES "[ \t]([.][a-z.]+)[ \t]+[0-9a-f]+[ \t]+${symbol}\n")
    set(section ${CMAKE_MATCH_1})
    message("${symbol}: ${section}")
    if(NOT section STREQUAL ".text" AND NOT section MATCHES "^[.]progmem")
      list(APPEND failures "${symbol} is in ${section}, not in flash (.text or .progmem)")
    endif()
  else()
    list(APPEND failures "${symbol} not found in ${ELF}")
  endif()
endforeach()
if(failures)
  list(JOIN failures "\n  " text)
  message(FATAL_ERROR "${text}")
endif()
