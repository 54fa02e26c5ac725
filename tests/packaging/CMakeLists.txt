# The .deb as a user gets it (tests/packaging/check_deb.sh), made from a
# release build: the gcc release build of tests/release when this build
# starts them, else this build itself when it is not a sanitizer build.
if(NOT UNIX OR APPLE OR NOT RONNY_BUILD_STATION)
  return()
endif()
if(RONNY_TEST_RELEASE_BUILDS)
  set(release_build ${RONNY_RELEASE_BUILD_DIR}/gcc)
elseif(NOT RONNY_SANITIZE)
  set(release_build ${PROJECT_BINARY_DIR})
else()
  message(STATUS "packaging.deb needs a release build: configure with RONNY_TEST_RELEASE_BUILDS=ON")
  return()
endif()
add_test(NAME packaging.deb
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_deb.sh ${release_build}
                 ${CMAKE_CURRENT_BINARY_DIR}/deb-check ${PROJECT_VERSION} ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR})
set_tests_properties(packaging.deb PROPERTIES TIMEOUT 600 LABELS packaging)
if(RONNY_TEST_RELEASE_BUILDS)
  set_tests_properties(packaging.deb PROPERTIES FIXTURES_REQUIRED release_gcc)
endif()

# A run from the build tree finds the bundled maze the same way as an
# installed one: the build stages the data beside bin/.
add_test(NAME packaging.build_tree_finds_bundled_maze
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/station_opens_bundled_maze.sh $<TARGET_FILE:ronny-station>
                 ${CMAKE_CURRENT_BINARY_DIR}/build-tree-run)
set_tests_properties(packaging.build_tree_finds_bundled_maze PROPERTIES TIMEOUT 120 LABELS packaging)
