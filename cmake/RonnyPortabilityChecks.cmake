# Compiles portable C sources with every C compiler the project promises:
# clang (-std=c99 -pedantic; warnings are errors with RONNY_WERROR; skipped
# when clang builds the rest, which compiles them so already) and avr-gcc for the
# ATmega1284P (-Os, with the AVR build's flash tables and 16-bit stream
# counts). Both run as part of the normal build; the AVR objects are listed
# in RONNY_PROTOCOL_AVR_OBJECTS for the tests of tests/protocol (their sizes,
# the decoder's header table in flash).
# Missing compilers are an error when the matching option asks for them,
# because CI installs them.
find_program(RONNY_CLANG NAMES clang clang-14)
if(CMAKE_C_COMPILER_ID STREQUAL "Clang")
  set(ronny_clang_check OFF)
else()
  set(ronny_clang_check ${RONNY_CLANG})
endif()
find_program(RONNY_AVR_GCC NAMES avr-gcc)
find_program(RONNY_AVR_SIZE NAMES avr-size)
find_program(RONNY_AVR_OBJDUMP NAMES avr-objdump)

# Includes are by folder from app/ ("protocol/ronny_protocol.h") and, for the
# AVR's flash header, from firmware/ ("avr/common/avr_flash.h").
function(ronny_portability_checks sources)
  set(flags -std=c99 -Wall -Wextra ${RONNY_WERROR_FLAG} -pedantic -I${PROJECT_SOURCE_DIR}/app)
  set(avr_flags -mmcu=atmega1284p -Os -I${PROJECT_SOURCE_DIR}/firmware
                [[-DRONNY_FLASH_HEADER="avr/common/avr_flash.h"]] -DRONNY_STREAM_COUNT_BITS=16)
  set(clang_objects)
  set(avr_objects)
  foreach(src IN LISTS sources)
    get_filename_component(stem ${src} NAME_WE)
    if(ronny_clang_check)
      set(obj ${CMAKE_CURRENT_BINARY_DIR}/portability/clang/${stem}.o)
      add_custom_command(OUTPUT ${obj}
        COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/portability/clang
        COMMAND ${CMAKE_C_COMPILER_LAUNCHER} ${RONNY_CLANG} ${flags} -c ${src} -o ${obj}
        DEPENDS ${src} IMPLICIT_DEPENDS C ${src}
        COMMENT "clang -std=c99 -pedantic: ${stem}.c" VERBATIM)
      list(APPEND clang_objects ${obj})
    endif()
    if(RONNY_AVR_GCC AND RONNY_BUILD_AVR)
      set(obj ${CMAKE_CURRENT_BINARY_DIR}/portability/avr/${stem}.o)
      add_custom_command(OUTPUT ${obj}
        COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/portability/avr
        COMMAND ${CMAKE_C_COMPILER_LAUNCHER} ${RONNY_AVR_GCC} ${flags} ${avr_flags} -c ${src} -o ${obj}
        DEPENDS ${src} IMPLICIT_DEPENDS C ${src}
        COMMENT "avr-gcc -mmcu=atmega1284p -Os: ${stem}.c" VERBATIM)
      list(APPEND avr_objects ${obj})
    endif()
  endforeach()
  if(NOT RONNY_CLANG)
    message(WARNING "clang not found: the protocol library's clang check is skipped")
  endif()
  add_custom_target(protocol_portability ALL DEPENDS ${clang_objects} ${avr_objects})
  if(RONNY_BUILD_AVR)
    if(NOT RONNY_AVR_GCC OR NOT RONNY_AVR_SIZE)
      message(FATAL_ERROR "avr-gcc/avr-size not found (Debian: gcc-avr binutils-avr avr-libc); "
                          "configure with -DRONNY_BUILD_AVR=OFF to build without them")
    endif()
  endif()
  set(RONNY_PROTOCOL_AVR_OBJECTS ${avr_objects} CACHE INTERNAL "The protocol library's AVR objects")
endfunction()
