# CMake toolchain file for the ATmega1284P with avr-gcc (Debian: gcc-avr,
# binutils-avr, avr-libc). Used by firmware/avr, which the main build
# configures as an ExternalProject:
#   cmake -S firmware/avr -B build-avr -DCMAKE_TOOLCHAIN_FILE=cmake/avr-gcc.cmake
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR avr)

find_program(AVR_GCC NAMES avr-gcc REQUIRED)
find_program(AVR_OBJCOPY NAMES avr-objcopy REQUIRED)
find_program(AVR_SIZE NAMES avr-size REQUIRED)

set(CMAKE_C_COMPILER ${AVR_GCC})
# A bare-metal compiler cannot link a test program without a startup file
# choice; compile-only checks are enough.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(RONNY_AVR_MCU atmega1284p CACHE STRING "avr-gcc -mmcu value")
set(CMAKE_C_FLAGS_INIT "-mmcu=${RONNY_AVR_MCU}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "-mmcu=${RONNY_AVR_MCU}")
set(CMAKE_C_FLAGS_MINSIZEREL_INIT "-Os")
set(CMAKE_C_FLAGS_RELEASE_INIT "-Os")

# Headers and libraries come from the avr-libc installation only.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
