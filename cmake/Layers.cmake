# A library of one layer (reference/, judge/, cli/'s reader) in its two builds: <name> over the
# plain libraries below it, and <name>_sanitized (SAMS_SANITIZE) over their sanitized builds,
# which the fuzz replays link (a plain and a sanitized core in one binary would clash).
#   sams_layer_library(<name> SOURCES ... [BELOW lib ...] [INCLUDES dir ...] [PUBLIC lib ...]
#                      [PRIVATE lib ...])
# BELOW: the project's libraries below, linked PUBLIC as <lib> and <lib>_sanitized; PUBLIC and
# PRIVATE: third-party libraries, the same in both builds.
function(sams_layer_library name)
  cmake_parse_arguments(L "" "" "SOURCES;BELOW;INCLUDES;PUBLIC;PRIVATE" ${ARGN})
  foreach(suffix IN ITEMS "" "_sanitized")
    set(lib ${name}${suffix})
    list(TRANSFORM L_BELOW APPEND "${suffix}" OUTPUT_VARIABLE below)
    add_library(${lib} STATIC ${L_SOURCES})
    target_include_directories(${lib} PUBLIC ${L_INCLUDES})
    target_link_libraries(${lib} PUBLIC ${below} ${L_PUBLIC} PRIVATE ${L_PRIVATE})
    target_compile_options(${lib} PRIVATE -Wall -Wextra)
    if(suffix)
      target_compile_options(${lib} PRIVATE ${SAMS_SANITIZE})
    endif()
  endforeach()
endfunction()
