# The production core: float32, C++ standard library only, strict warnings.
add_library(sams_core
  src/status.cpp
  src/vehicle.cpp
  src/braking_model.cpp
  src/safety_zone.cpp
  src/convex_hull.cpp
  src/sampling.cpp
  src/pipeline.cpp)
add_library(sams::core ALIAS sams_core)
target_include_directories(sams_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(sams_core PUBLIC cxx_std_20)
target_compile_options(sams_core PRIVATE
  -Wall -Wextra -Wconversion -Wdouble-promotion -Wswitch-enum -Wshadow -Werror
  -fno-exceptions -fno-rtti)
