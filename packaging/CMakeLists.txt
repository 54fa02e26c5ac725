# Installing and packaging: desktop integration, icons, man pages, bundled
# data, and CPack (.deb and .tar.gz here; NSIS and an app bundle on Windows and
# macOS, see packaging/README.md).
set(RONNY_APP_ID org.ronnyrobot.Station)
set(RONNY_PACKAGE_NAME ronny-station)
set(CPACK_PACKAGE_CONTACT "Ronny developers <ronny@ronnyrobot.org>")

# ronny_bundled_data(<kind> <pattern>): the files of resources/<kind> that
# match, installed into share/ronny/<kind> and staged into the same place in
# the build tree (cmake/RonnyLayout.cmake), kept up to date by the build.
function(ronny_bundled_data kind pattern)
  file(GLOB files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/resources/${kind}/${pattern})
  install(FILES ${files} DESTINATION ${RONNY_DATA_DIR}/${kind})
  set(staged)
  foreach(file IN LISTS files)
    get_filename_component(name ${file} NAME)
    set(copy ${RONNY_BUILD_DATA_DIR}/${kind}/${name})
    add_custom_command(OUTPUT ${copy} COMMAND ${CMAKE_COMMAND} -E copy ${file} ${copy}
                       DEPENDS ${file} VERBATIM)
    list(APPEND staged ${copy})
  endforeach()
  add_custom_target(ronny_bundled_${kind} ALL DEPENDS ${staged})
endfunction()

# Bundled data: mazes, robot profiles, sample recordings and sample byte streams.
ronny_bundled_data(mazes "*.txt")
ronny_bundled_data(robots "*.txt")
ronny_bundled_data(recordings "*.ronnyrec")
ronny_bundled_data(samples "*.bin")

if(UNIX AND NOT APPLE)
  include(${CMAKE_CURRENT_SOURCE_DIR}/linux/desktop.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/linux/debian.cmake)
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/manpages.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/cpack.cmake)
