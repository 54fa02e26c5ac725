# ronny-station: the Qt 6 ground station. ronny::station is the window
# that joins links, models and widgets, its command line and settings;
# tests and benchmarks link exactly the code the program runs.
set(CMAKE_AUTOMOC ON)
include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
ronny_app_library(station ${RONNY_STATION_SOURCES})
# The maze a new user sees first (resources/mazes, bundled with the
# programs; its folder: ronny::os).
set_source_files_properties(bundled_maze.cpp PROPERTIES COMPILE_DEFINITIONS
  "RONNY_DEFAULT_MAZE_NAME=\"09-goal-far.txt\"")
target_link_libraries(ronny_station PUBLIC ronny::widgets ronny::session ronny::link ronny::model ronny::version
                                           ronny::gamepad ronny::teleop ronny::bringup Qt6::Widgets
                                    PRIVATE ronny::os)

add_executable(ronny-station main.cpp)
target_link_libraries(ronny-station PRIVATE ronny::station)
ronny_warnings(ronny-station)
ronny_program(ronny-station)

# The Swedish translation: translations/ronny_station_sv.ts (Qt Linguist),
# compiled by lrelease into the program as the resource
# :/i18n/ronny_station_sv.qm (station_language.hpp). Without Qt's Linguist
# tools the station is built in English only.
set(RONNY_STATION_TS_FILES ${CMAKE_CURRENT_SOURCE_DIR}/translations/ronny_station_sv.ts
    CACHE INTERNAL "The station's Qt Linguist translations")
# The folders whose texts the window shows (lupdate reads them). The
# station's command line (--help, its man page) stays English, as the
# `ronny` tool does.
set(RONNY_STATION_TRANSLATED_FOLDERS station widgets session link model mission teleop gamepad)
set(station_translated_sources)
foreach(folder IN LISTS RONNY_STATION_TRANSLATED_FOLDERS)
  file(GLOB folder_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/app/${folder}/*.cpp ${PROJECT_SOURCE_DIR}/app/${folder}/*.hpp)
  list(APPEND station_translated_sources ${folder_sources})
endforeach()
list(FILTER station_translated_sources EXCLUDE REGEX "/app/station/(command_line\\.cpp|main\\.cpp)$")
list(SORT station_translated_sources)
set(RONNY_STATION_TRANSLATED_SOURCES ${station_translated_sources}
    CACHE INTERNAL "The sources whose texts the station's translations cover")
# lupdate's list of files (one a line), for the translations' test and for
# the target that brings the .ts up to date with the sources.
list(JOIN station_translated_sources "\n" station_translated_lines)
file(WRITE ${PROJECT_BINARY_DIR}/station_translated_sources.lst "${station_translated_lines}\n")
find_package(Qt6 6.2 QUIET COMPONENTS LinguistTools)
if(TARGET Qt6::lrelease AND TARGET Qt6::lupdate)
  set(RONNY_HAVE_TRANSLATIONS ON CACHE INTERNAL "Qt's Linguist tools were found")
  qt_add_lrelease(ronny_station TS_FILES ${RONNY_STATION_TS_FILES} QM_FILES_OUTPUT_VARIABLE station_qm_files)
  qt_add_resources(ronny_station station_translations PREFIX /i18n BASE ${CMAKE_CURRENT_BINARY_DIR}
                   FILES ${station_qm_files})
  # Brings the .ts in the source tree up to date with the sources (new texts
  # come in unfinished, for Qt Linguist); tests/station's
  # station.translations_current fails until that is done and translated.
  add_custom_target(ronny_station_ts_update
    COMMAND Qt6::lupdate -silent -locations none -no-ui-lines @${PROJECT_BINARY_DIR}/station_translated_sources.lst
            -ts ${RONNY_STATION_TS_FILES}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    COMMENT "Updating the station's translations from the sources")
else()
  set(RONNY_HAVE_TRANSLATIONS OFF CACHE INTERNAL "Qt's Linguist tools were found")
  message(STATUS "ronny-station: Qt's Linguist tools (qt6-l10n-tools, qt6-tools-dev) not found: "
                 "the station is built in English only")
endif()
