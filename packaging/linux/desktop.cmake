# Freedesktop integration: .desktop file, AppStream metainfo, hicolor icons.
set(icon_svg ${PROJECT_SOURCE_DIR}/resources/icons/ronny-station.svg)
install(FILES ${CMAKE_CURRENT_LIST_DIR}/${RONNY_APP_ID}.desktop
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
configure_file(${CMAKE_CURRENT_LIST_DIR}/${RONNY_APP_ID}.metainfo.xml
               ${CMAKE_CURRENT_BINARY_DIR}/${RONNY_APP_ID}.metainfo.xml @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${RONNY_APP_ID}.metainfo.xml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${icon_svg} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)

# PNG sizes are rendered from the one SVG at build time.
find_program(RONNY_RSVG_CONVERT rsvg-convert)
if(NOT RONNY_RSVG_CONVERT)
  message(FATAL_ERROR "rsvg-convert not found (Debian: librsvg2-bin): it renders the PNG icons")
endif()
set(pngs)
foreach(size 16 24 32 48 64 128 256)
  set(png ${CMAKE_CURRENT_BINARY_DIR}/icons/${size}x${size}/ronny-station.png)
  add_custom_command(OUTPUT ${png}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/icons/${size}x${size}
    COMMAND ${RONNY_RSVG_CONVERT} -w ${size} -h ${size} -o ${png} ${icon_svg}
    DEPENDS ${icon_svg} COMMENT "Icon ${size}x${size}" VERBATIM)
  install(FILES ${png} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
  list(APPEND pngs ${png})
endforeach()
add_custom_target(ronny_icons ALL DEPENDS ${pngs})
