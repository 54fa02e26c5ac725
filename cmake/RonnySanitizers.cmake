# RONNY_SANITIZE: the address and undefined-behaviour sanitizers on every
# target of the build (the debug preset, clang's). Their runtimes come with
# the compiler: gcc's in libasan and libubsan, clang's in its compiler-rt
# package (Debian 12: libclang-rt-dev, scripts/packages.txt; Ubuntu 22.04:
# part of clang's own packages). A compiler without them fails here, at
# configure time, with the package to install.
if(NOT RONNY_SANITIZE)
  return()
endif()
set(ronny_sanitizer_flags -fsanitize=address,undefined -fno-omit-frame-pointer
                          -fno-sanitize-recover=undefined)

include(CheckCXXSourceCompiles)
list(JOIN ronny_sanitizer_flags " " CMAKE_REQUIRED_FLAGS)
set(CMAKE_REQUIRED_LINK_OPTIONS -fsanitize=address,undefined)
check_cxx_source_compiles("int main() { return 0; }" RONNY_SANITIZERS_LINK)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
if(NOT RONNY_SANITIZERS_LINK)
  message(FATAL_ERROR "${CMAKE_CXX_COMPILER} cannot link a program with -fsanitize=address,undefined: "
                      "its sanitizer runtime is missing (clang on Debian: libclang-rt-dev). "
                      "Configure with -DRONNY_SANITIZE=OFF to build without the sanitizers.")
endif()

add_compile_options(${ronny_sanitizer_flags})
add_link_options(-fsanitize=address,undefined)
