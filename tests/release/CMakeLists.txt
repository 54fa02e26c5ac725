# The release preset built end to end (configure, build with tests on, run
# the tests) in builds of their own, with gcc and with clang, warnings as
# errors: what the README's "Install from the package" does must work with
# both compilers. The gcc build is also the one the packaging test packs.
# On with RONNY_TEST_RELEASE_BUILDS (the debug/CI preset); the release builds
# themselves turn it off.
if(NOT RONNY_TEST_RELEASE_BUILDS)
  return()
endif()
find_program(RONNY_GCC NAMES gcc REQUIRED)
find_program(RONNY_GXX NAMES g++ REQUIRED)
find_program(RONNY_CLANG_C NAMES clang clang-14 REQUIRED)
find_program(RONNY_CLANG_CXX NAMES clang++ clang++-14 REQUIRED)

foreach(compiler gcc clang)
  # gcc's build runs the tests; clang's compiles everything warning-free
  # (the same tests twice would add minutes to every CI run).
  if(compiler STREQUAL gcc)
    set(cc ${RONNY_GCC})
    set(cxx ${RONNY_GXX})
    set(mode build-and-test)
  else()
    set(cc ${RONNY_CLANG_C})
    set(cxx ${RONNY_CLANG_CXX})
    set(mode build-only)
  endif()
  add_test(NAME release.${compiler}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/build_release.sh ${PROJECT_SOURCE_DIR}
                   ${RONNY_RELEASE_BUILD_DIR}/${compiler} ${cc} ${cxx} ${mode})
  # Each build uses every core, and its timing tests must not compete with
  # other tests for them (nor the other tests' with it): alone, and first
  # (they are the longest tests).
  set_tests_properties(release.${compiler} PROPERTIES
    TIMEOUT 1800 COST 10000 RUN_SERIAL TRUE LABELS release
    FIXTURES_SETUP release_${compiler})
endforeach()
