# Prints the sizes of AVR images and checks them against the chip budget.
#
#   cmake -DAVR_SIZE=<avr-size> -DIMAGE_DIR=<dir> -DIMAGES=control,sensor,comm
#         [-DFLASH_LIMIT=32768] [-DRAM_LIMIT=4096] [-DREPORT=<file>] [-DCHECK=OFF]
#         -P avr_size.cmake
#
# Image <name> is <IMAGE_DIR>/ronny_<name>.elf. Flash is .text + .data (the
# initial values of .data are stored in flash); RAM is .data + .bss +
# .noinit. Fails when an image is missing or over a limit, unless CHECK is
# OFF (after each link, to record the sizes without failing the build; the
# ctest test firmware.avr.image_size checks). With REPORT, the output is also
# written to that file.
foreach(required AVR_SIZE IMAGE_DIR IMAGES)
  if(NOT DEFINED ${required})
    message(FATAL_ERROR "avr_size.cmake: -D${required}=... is required")
  endif()
endforeach()
# Commas separate images too (a ctest command line cannot carry ";").
string(REPLACE "," ";" IMAGES "${IMAGES}")
if(NOT DEFINED FLASH_LIMIT)
  set(FLASH_LIMIT 32768)
endif()
if(NOT DEFINED CHECK)
  set(CHECK ON)
endif()
if(NOT DEFINED RAM_LIMIT)
  set(RAM_LIMIT 4096)
endif()

function(section_size sysv section out)
  set(bytes 0)
  if(sysv MATCHES "(^|\n)\\${section}[ \t]+([0-9]+)")
    set(bytes ${CMAKE_MATCH_2})
  endif()
  set(${out} ${bytes} PARENT_SCOPE)
endfunction()

set(failures "")
set(report "")
foreach(image IN LISTS IMAGES)
  set(elf ${IMAGE_DIR}/ronny_${image}.elf)
  if(NOT EXISTS ${elf})
    list(APPEND failures "ronny_${image}.elf is missing (not built?)")
    continue()
  endif()
  execute_process(COMMAND ${AVR_SIZE} -A -d ${elf} OUTPUT_VARIABLE sysv RESULT_VARIABLE rc)
  execute_process(COMMAND ${AVR_SIZE} -C --mcu=atmega1284p ${elf} OUTPUT_VARIABLE avr_format)
  if(NOT rc EQUAL 0)
    list(APPEND failures "avr-size failed on ronny_${image}.elf")
    continue()
  endif()
  section_size("${sysv}" .text text)
  section_size("${sysv}" .data data)
  section_size("${sysv}" .bss bss)
  section_size("${sysv}" .noinit noinit)
  math(EXPR flash "${text} + ${data}")
  math(EXPR ram "${data} + ${bss} + ${noinit}")
  string(APPEND report "${avr_format}")
  string(APPEND report "ronny_${image}: flash ${flash} B (limit ${FLASH_LIMIT}), "
                       "RAM ${ram} B (data ${data} + bss ${bss} + noinit ${noinit}, "
                       "limit ${RAM_LIMIT})\n\n")
  if(flash GREATER FLASH_LIMIT)
    list(APPEND failures "ronny_${image}: flash ${flash} B > ${FLASH_LIMIT} B")
  endif()
  if(ram GREATER RAM_LIMIT)
    list(APPEND failures "ronny_${image}: RAM ${ram} B > ${RAM_LIMIT} B")
  endif()
endforeach()

message("${report}")
if(DEFINED REPORT)
  file(WRITE ${REPORT} "${report}")
endif()
if(failures AND CHECK)
  list(JOIN failures "\n  " text)
  message(FATAL_ERROR "AVR size budget:\n  ${text}")
endif()
