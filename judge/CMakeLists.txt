# judge/: each requirement's check (docs/requirements.md §4), written once and used by the
# properties, the fuzz targets, `sams replay`, `sams compare`, the numerical survey and the
# evidence. Depends on reference/ (instantiations, oracles, simulator) and core/ only.
add_library(sams_judge STATIC
  verdict.cpp)
add_library(sams::judge ALIAS sams_judge)
target_include_directories(sams_judge PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sams_judge PUBLIC sams_reference)
target_compile_options(sams_judge PRIVATE -Wall -Wextra)
