# ronny_app_library(<folder> <sources...>): the one library of app/<folder>,
# ronny_<folder> with the alias ronny::<folder>, built with the project's
# warnings; its users include its headers by folder ("<folder>/name.hpp").
function(ronny_app_library folder)
  add_library(ronny_${folder} STATIC ${ARGN})
  add_library(ronny::${folder} ALIAS ronny_${folder})
  target_include_directories(ronny_${folder} PUBLIC ${PROJECT_SOURCE_DIR}/app)
  ronny_warnings(ronny_${folder})
endfunction()
