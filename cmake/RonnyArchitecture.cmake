# The allowed dependencies: which library or program of app/ and firmware/
# links what, in one table. docs/architecture.md draws the same graph and
# shows this table; ronny_check_architecture() (called at the end of the top
# CMakeLists.txt) fails the configuration when a target links anything its
# row does not list, lacks something it lists, has no row, or when the
# documentation's table says otherwise.
#
# Names: a target ronny_<name> is written ronny::<name> (its alias); the
# programs by their names (ronny, ronny-station, ronny-emu); libraries from
# outside the project as CMake knows them (Qt6::Core, m). A row lists what
# the target links itself (PUBLIC and PRIVATE), not what comes through those.

# ronny_may_link(<target> [<library>...] [OPTIONAL <library>...]): the row
# of one target. An OPTIONAL library is linked where it was found at build
# time (the station builds without it).
function(ronny_may_link target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "OPTIONAL")
  set(required ${arg_UNPARSED_ARGUMENTS})
  list(SORT required)
  set_property(GLOBAL APPEND PROPERTY RONNY_ARCHITECTURE_TARGETS ${target})
  set_property(GLOBAL PROPERTY RONNY_ARCHITECTURE_LINKS_${target} "${required}")
  set_property(GLOBAL PROPERTY RONNY_ARCHITECTURE_OPTIONAL_${target} "${arg_OPTIONAL}")
endfunction()

# The generated version header, for everything that shows or records it.
ronny_may_link(ronny::version)
# app/
ronny_may_link(ronny::protocol)
ronny_may_link(ronny::protocol_cpp     ronny::protocol nlohmann_json::nlohmann_json)
ronny_may_link(ronny::recording        ronny::protocol_cpp ronny::version)
ronny_may_link(ronny::os)
ronny_may_link(ronny::pose             ronny::protocol_cpp ronny::sim_world)
ronny_may_link(ronny::runscore         ronny::recording ronny::protocol_cpp ronny::fw_control)
ronny_may_link(ronny::bringup          ronny::protocol_cpp ronny::fw_control ronny::fw_sensor ronny::sim_maze)
ronny_may_link(ronny::mission_score)
ronny_may_link(ronny::mission          ronny::mission_score ronny::recording ronny::runscore ronny::protocol_cpp)
ronny_may_link(ronny::report_page      ronny::mission ronny::pose Qt6::Gui)
ronny_may_link(ronny::model            ronny::mission ronny::recording ronny::protocol_cpp ronny::pose ronny::runscore
                                       Qt6::Core)
ronny_may_link(ronny::link             ronny::protocol_cpp ronny::recording ronny::mission ronny::sim Qt6::Core
                                       Qt6::SerialPort)
ronny_may_link(ronny::session          ronny::link ronny::model ronny::protocol ronny::version Qt6::Core)
ronny_may_link(ronny::gamepad          Qt6::Core OPTIONAL SDL2::SDL2)
ronny_may_link(ronny::teleop           ronny::session ronny::gamepad Qt6::Core)
ronny_may_link(ronny::widgets          ronny::session ronny::teleop ronny::link ronny::model ronny::mission ronny::runscore
                                       ronny::report_page ronny::version Qt6::Gui Qt6::Widgets)
ronny_may_link(ronny::station          ronny::widgets ronny::session ronny::link ronny::model ronny::os ronny::version
                                       ronny::gamepad ronny::teleop ronny::bringup Qt6::Widgets)
ronny_may_link(ronny-station           ronny::station)
ronny_may_link(ronny                   ronny::protocol_cpp ronny::recording ronny::mission ronny::pose ronny::sim ronny::os
                                       ronny::report_page ronny::version ronny::bringup Qt6::Gui)
# firmware/core: C99, nothing but the protocol library and each other
ronny_may_link(ronny::fw_bus           ronny::protocol)
ronny_may_link(ronny::fw_calibration   ronny::fw_bus ronny::protocol)
ronny_may_link(ronny::fw_control       ronny::fw_calibration ronny::fw_bus ronny::protocol)
ronny_may_link(ronny::fw_sensor        ronny::fw_calibration ronny::fw_bus ronny::protocol)
ronny_may_link(ronny::fw_comm          ronny::fw_bus ronny::protocol)
ronny_may_link(ronny::ir_polynomial    ronny::protocol m)
ronny_may_link(ronny::ir_table_generator ronny::ir_polynomial m)
# firmware/sim
ronny_may_link(ronny::sim_maze)
ronny_may_link(ronny::sim_world        ronny::sim_maze ronny::fw_sensor ronny::ir_polynomial ronny::protocol
                                       ronny::mission_score nlohmann_json::nlohmann_json)
ronny_may_link(ronny::sim              ronny::sim_world ronny::fw_control ronny::fw_sensor ronny::fw_comm
                                       ronny::fw_calibration ronny::fw_bus ronny::protocol)
# firmware/emu: simavr (GPL-3) only here, in a program nothing links
ronny_may_link(ronny::emu_bus)
ronny_may_link(ronny::emu              ronny::emu_bus ronny::sim_world PkgConfig::SIMAVR)
ronny_may_link(ronny::emu_leak_suppressions)
ronny_may_link(ronny-emu               ronny::emu ronny::emu_leak_suppressions ronny::sim ronny::recording ronny::os
                                       ronny::version nlohmann_json::nlohmann_json)

# The name of a target or link item in the table's terms.
function(ronny_architecture_name item out)
  if(TARGET ${item})
    get_target_property(aliased ${item} ALIASED_TARGET)
    if(aliased)
      set(item ${aliased})
    endif()
  endif()
  string(REGEX REPLACE "^ronny_" "ronny::" item "${item}")
  set(${out} ${item} PARENT_SCOPE)
endfunction()

# Every library and program defined in `directory` and below it.
function(ronny_architecture_collect directory out)
  get_property(targets DIRECTORY ${directory} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirectories DIRECTORY ${directory} PROPERTY SUBDIRECTORIES)
  foreach(subdirectory IN LISTS subdirectories)
    ronny_architecture_collect(${subdirectory} below)
    list(APPEND targets ${below})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()

# The rows of docs/architecture.md's table: "| `name` | `folder` | links | outside |",
# as <prefix>_NAMES, <prefix>_FOLDER_<name> and <prefix>_LINKS_<name>.
function(ronny_architecture_read_doc file prefix)
  file(STRINGS ${file} lines REGEX "^\\| `[^`]+` \\| `[^`]+` \\|")
  set(names)
  foreach(line IN LISTS lines)
    string(REGEX MATCH "^\\| `([^`]+)` \\| `([^`]+)` \\|(.*)$" matched "${line}")
    set(name ${CMAKE_MATCH_1})
    set(folder ${CMAKE_MATCH_2})
    string(REGEX MATCHALL "`[^`]+`" links "${CMAKE_MATCH_3}")
    string(REPLACE "`" "" links "${links}")
    list(SORT links)
    list(APPEND names ${name})
    set(${prefix}_FOLDER_${name} ${folder} PARENT_SCOPE)
    set(${prefix}_LINKS_${name} "${links}" PARENT_SCOPE)
  endforeach()
  set(${prefix}_NAMES ${names} PARENT_SCOPE)
endfunction()

function(ronny_check_architecture)
  set(doc ${PROJECT_SOURCE_DIR}/docs/architecture.md)
  set_property(DIRECTORY ${PROJECT_SOURCE_DIR} APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${doc})
  get_property(rows GLOBAL PROPERTY RONNY_ARCHITECTURE_TARGETS)
  set(problems)

  # The libraries and programs of the project's sources: those of the top
  # folder, app/ and firmware/ (the tests may link anything).
  ronny_architecture_collect(${PROJECT_SOURCE_DIR} all)
  set(targets)
  foreach(target IN LISTS all)
    # The object library qt_add_resources makes for a library's resources
    # (the station's translations) is part of that library.
    if(target MATCHES "_resources_[0-9]+$")
      continue()
    endif()
    get_target_property(type ${target} TYPE)
    get_target_property(source_dir ${target} SOURCE_DIR)
    file(RELATIVE_PATH folder ${PROJECT_SOURCE_DIR} ${source_dir})
    if(type MATCHES "^(STATIC_LIBRARY|SHARED_LIBRARY|OBJECT_LIBRARY|INTERFACE_LIBRARY|EXECUTABLE)$"
       AND (folder STREQUAL "" OR folder MATCHES "^(app|firmware)/"))
      list(APPEND targets ${target})
    endif()
  endforeach()
  foreach(target IN LISTS targets)
    get_target_property(type ${target} TYPE)
    ronny_architecture_name(${target} name)
    if(NOT name IN_LIST rows)
      list(APPEND problems "${name} has no row in cmake/RonnyArchitecture.cmake")
      continue()
    endif()
    if(type STREQUAL "INTERFACE_LIBRARY")
      get_target_property(items ${target} INTERFACE_LINK_LIBRARIES)
    else()
      get_target_property(items ${target} LINK_LIBRARIES)
    endif()
    set(links)
    foreach(item IN LISTS items)
      if(item)
        ronny_architecture_name(${item} linked)
        list(APPEND links ${linked})
      endif()
    endforeach()
    list(REMOVE_DUPLICATES links)
    get_property(optional GLOBAL PROPERTY RONNY_ARCHITECTURE_OPTIONAL_${name})
    if(optional)
      list(REMOVE_ITEM links ${optional})
    endif()
    list(SORT links)
    get_property(allowed GLOBAL PROPERTY RONNY_ARCHITECTURE_LINKS_${name})
    if(NOT "${links}" STREQUAL "${allowed}")
      list(JOIN links " " links_text)
      list(JOIN allowed " " allowed_text)
      list(APPEND problems "${name} links [${links_text}], its row says [${allowed_text}]")
    endif()
  endforeach()

  # The documentation's table: the same rows, and each target in its folder.
  ronny_architecture_read_doc(${doc} doc)
  foreach(name IN LISTS rows)
    if(NOT name IN_LIST doc_NAMES)
      list(APPEND problems "docs/architecture.md's table has no row for ${name}")
      continue()
    endif()
    get_property(allowed GLOBAL PROPERTY RONNY_ARCHITECTURE_LINKS_${name})
    get_property(optional GLOBAL PROPERTY RONNY_ARCHITECTURE_OPTIONAL_${name})
    list(APPEND allowed ${optional})
    list(SORT allowed)
    if(NOT "${doc_LINKS_${name}}" STREQUAL "${allowed}")
      list(JOIN doc_LINKS_${name} " " doc_text)
      list(JOIN allowed " " allowed_text)
      list(APPEND problems "docs/architecture.md says ${name} links [${doc_text}], "
                           "cmake/RonnyArchitecture.cmake says [${allowed_text}]")
    endif()
  endforeach()
  foreach(name IN LISTS doc_NAMES)
    if(NOT name IN_LIST rows)
      list(APPEND problems "docs/architecture.md's table has ${name}, which cmake/RonnyArchitecture.cmake has not")
    endif()
  endforeach()
  foreach(target IN LISTS targets)
    ronny_architecture_name(${target} name)
    if(name IN_LIST doc_NAMES)
      get_target_property(source_dir ${target} SOURCE_DIR)
      file(RELATIVE_PATH folder ${PROJECT_SOURCE_DIR} ${source_dir})
      if(folder STREQUAL "")
        set(folder CMakeLists.txt)
      endif()
      if(NOT folder STREQUAL doc_FOLDER_${name})
        list(APPEND problems "docs/architecture.md puts ${name} in ${doc_FOLDER_${name}}, it is made in ${folder}")
      endif()
    endif()
  endforeach()

  if(problems)
    list(JOIN problems "\n  " text)
    message(FATAL_ERROR "The libraries do not follow the architecture (cmake/RonnyArchitecture.cmake, "
                        "docs/architecture.md):\n  ${text}")
  endif()
endfunction()
