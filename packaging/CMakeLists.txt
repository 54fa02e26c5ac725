# Installing and packaging: desktop integration, icons, man pages, bundled
# data, and CPack (.deb and .tar.gz here; NSIS and an app bundle on Windows and
# macOS, see packaging/README.md).
set(RONNY_APP_ID org.ronnyrobot.Station)
set(RONNY_DATA_DIR ${CMAKE_INSTALL_DATADIR}/ronny)

# Bundled data: mazes and sample recordings.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/mazes/ DESTINATION ${RONNY_DATA_DIR}/mazes
        FILES_MATCHING PATTERN "*.txt")
if(EXISTS ${PROJECT_SOURCE_DIR}/resources/recordings)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/recordings/
          DESTINATION ${RONNY_DATA_DIR}/recordings PATTERN "README*" EXCLUDE)
endif()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/samples/ DESTINATION ${RONNY_DATA_DIR}/samples
        FILES_MATCHING PATTERN "*.bin")

if(UNIX AND NOT APPLE)
  include(${CMAKE_CURRENT_SOURCE_DIR}/linux/desktop.cmake)
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/manpages.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/cpack.cmake)
