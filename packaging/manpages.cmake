# Man pages generated from each program's own --help and --version with
# help2man, so they can never drift from the programs.
find_program(RONNY_HELP2MAN help2man)
find_program(RONNY_GZIP gzip)
if(NOT RONNY_HELP2MAN OR NOT RONNY_GZIP)
  message(WARNING "help2man or gzip not found (Debian: help2man): no man pages")
  return()
endif()

function(ronny_manpage target description)
  set(page ${CMAKE_CURRENT_BINARY_DIR}/man/${target}.1)
  add_custom_command(OUTPUT ${page}.gz
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/man
    COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen
            ${RONNY_HELP2MAN} --no-info --section=1 --name=${description}
            --output=${page} $<TARGET_FILE:${target}>
    COMMAND ${RONNY_GZIP} -9nf ${page}
    DEPENDS ${target} COMMENT "Man page of ${target}" VERBATIM)
  add_custom_target(${target}_manpage ALL DEPENDS ${page}.gz)
  install(FILES ${page}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endfunction()

ronny_manpage(ronny "tools of the Ronny rescue robot: protocol, simulator, recordings")
if(TARGET ronny-station)
  ronny_manpage(ronny-station "ground station of the Ronny rescue robot")
endif()
