# The station's translations are complete and current: lupdate reads the
# sources into a copy of each .ts in the build tree (as the
# ronny_station_ts_update target does to the source tree), and the test fails
#  - on an entry lupdate leaves unfinished (a new text, or one never
#    translated), vanished or obsolete (a text the sources no longer have),
#    or with an empty translation;
#  - when the copy differs from the .ts in the tree (the tree is not current:
#    build ronny_station_ts_update, translate the new texts in Qt Linguist).
# Run as: cmake -DLUPDATE=... -DSOURCES_LIST=... -DOUTPUT_DIR=... -DTS_FILES=a;b -P translations_check.cmake
cmake_minimum_required(VERSION 3.22)
set(problems)
foreach(ts IN LISTS TS_FILES)
  get_filename_component(name ${ts} NAME)
  set(copy ${OUTPUT_DIR}/${name})
  file(MAKE_DIRECTORY ${OUTPUT_DIR})
  configure_file(${ts} ${copy} COPYONLY)
  execute_process(COMMAND ${LUPDATE} -silent -locations none -no-ui-lines @${SOURCES_LIST} -ts ${copy}
                  RESULT_VARIABLE status OUTPUT_QUIET ERROR_QUIET)
  if(NOT status EQUAL 0)
    string(APPEND problems "\n  ${name}: lupdate failed (${status})")
    continue()
  endif()
  file(READ ${copy} updated)
  # One <message> at a time (CMake has no lazy regular expressions: cut at
  # each end tag).
  set(rest "${updated}")
  set(count 0)
  while(TRUE)
    string(FIND "${rest}" "</message>" end)
    if(end EQUAL -1)
      break()
    endif()
    string(SUBSTRING "${rest}" 0 ${end} message)
    math(EXPR next "${end} + 10")
    string(SUBSTRING "${rest}" ${next} -1 rest)
    math(EXPR count "${count} + 1")
    string(REGEX MATCH "<source>([^<]*)</source>" ignored "${message}")
    set(source "${CMAKE_MATCH_1}")
    if(message MATCHES "type=\"(unfinished|vanished|obsolete)\"")
      string(APPEND problems "\n  ${name}: ${CMAKE_MATCH_1}: \"${source}\"")
    elseif(message MATCHES "<translation[^>]*/>|<translation[^>]*></translation>|<numerusform></numerusform>")
      string(APPEND problems "\n  ${name}: empty translation: \"${source}\"")
    endif()
  endwhile()
  if(count EQUAL 0)
    string(APPEND problems "\n  ${name}: no messages (lupdate found no texts?)")
  endif()
  file(READ ${ts} tree)
  if(NOT tree STREQUAL updated)
    string(APPEND problems "\n  ${name} in the source tree is not what lupdate makes of the sources now (build the target ronny_station_ts_update)")
  endif()
  message(STATUS "${name}: ${count} messages")
endforeach()
if(problems)
  message(FATAL_ERROR "The station's translations are not complete:${problems}")
endif()
