# cmake -DSOURCE_DIR=<repository> -P include_style.cmake
#
# One include style (docs/architecture.md, "The rules"): every quoted
# #include names its file by its path from one root, the root of its part
# of the tree: app/ ("link/serial_link.hpp"), firmware/ ("core/bus/bus_queue.h")
# or, for the tests' own helpers, the repository ("tests/support/event_loop.hpp");
# the generated version header is "version/ronny_version.h". A bare name, a
# path that is not from its root ("../x.h", "mission/mission.h") or a path
# that exists under two roots fails, with the file and line.
cmake_minimum_required(VERSION 3.22)
if(NOT SOURCE_DIR)
  message(FATAL_ERROR "SOURCE_DIR (the repository) must be given")
endif()
file(GLOB_RECURSE sources LIST_DIRECTORIES false
     ${SOURCE_DIR}/app/*.c ${SOURCE_DIR}/app/*.h ${SOURCE_DIR}/app/*.cpp ${SOURCE_DIR}/app/*.hpp
     ${SOURCE_DIR}/firmware/*.c ${SOURCE_DIR}/firmware/*.h ${SOURCE_DIR}/firmware/*.cpp ${SOURCE_DIR}/firmware/*.hpp
     ${SOURCE_DIR}/tests/*.c ${SOURCE_DIR}/tests/*.h ${SOURCE_DIR}/tests/*.cpp ${SOURCE_DIR}/tests/*.hpp)
set(generated version/ronny_version.h)
set(problems)
set(count 0)
foreach(source IN LISTS sources)
  file(STRINGS ${source} lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"")
  file(RELATIVE_PATH where ${SOURCE_DIR} ${source})
  foreach(line IN LISTS lines)
    math(EXPR count "${count} + 1")
    string(REGEX MATCH "\"([^\"]*)\"" quoted "${line}")
    set(name ${CMAKE_MATCH_1})
    if(name IN_LIST generated)
      continue()
    endif()
    set(found)
    if(name MATCHES "^tests/")
      if(EXISTS ${SOURCE_DIR}/${name})
        list(APPEND found ${name})
      endif()
    elseif(name MATCHES "/" AND NOT name MATCHES "(^|/)\\.\\.?/")
      foreach(root app firmware)
        if(EXISTS ${SOURCE_DIR}/${root}/${name})
          list(APPEND found ${root}/${name})
        endif()
      endforeach()
    endif()
    list(LENGTH found roots)
    if(NOT roots EQUAL 1)
      list(APPEND problems "${where}: \"${name}\" is not a path from app/, firmware/ or the repository (tests/)")
    endif()
  endforeach()
endforeach()
if(problems)
  list(LENGTH problems n)
  list(JOIN problems "\n  " text)
  message(FATAL_ERROR "${n} of ${count} includes do not follow the include style:\n  ${text}")
endif()
message(STATUS "${count} includes, all by their path from their root")
