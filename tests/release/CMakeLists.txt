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
    set(priority "")
  else()
    set(cc ${RONNY_CLANG_C})
    set(cxx ${RONNY_CLANG_CXX})
    set(mode build-only)
    # At the lowest priority: it compiles while the other tests leave the
    # cores idle (most of them wait for timers and pseudo-terminals) and
    # takes nothing from them when they don't.
    set(priority nice -n 19)
  endif()
  add_test(NAME release.${compiler}
           COMMAND ${priority} ${CMAKE_CURRENT_SOURCE_DIR}/build_release.sh ${PROJECT_SOURCE_DIR}
                   ${RONNY_RELEASE_BUILD_DIR}/${compiler} ${cc} ${cxx} ${mode})
  set_tests_properties(release.${compiler} PROPERTIES
    TIMEOUT 1800 LABELS release FIXTURES_SETUP release_${compiler})
endforeach()
# The gcc build uses every core, and its timing tests must not compete with
# other tests for them (nor the other tests' with it): alone, and first (the
# longest test). Then the clang build starts beside the other tests, in a
# slot of its own: scripts/test.sh gives ctest one more slot than cores.
set_tests_properties(release.gcc PROPERTIES COST 10000 RUN_SERIAL TRUE)
set_tests_properties(release.clang PROPERTIES COST 5000)
