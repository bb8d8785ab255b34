# The fixed-scene program for one Cortex-M (SAMS_TARGET_CPU m4f or m7), built with
# target/arm-none-eabi.cmake by the host build's ExternalProject (target/CMakeLists.txt):
#   libsams_core.a  core/src with the core's flags and warnings, plus -fstack-usage and
#                   -fcallgraph-info=su for target/stack_bound.py
#   fixed_scenes.elf  the program, linked without newlib's startup files (startup.cpp, mps2.ld)
cmake_minimum_required(VERSION 3.25)
project(sams_target LANGUAGES C CXX)

set(SAMS_SOURCE_DIR "" CACHE PATH "the repository")
set(SAMS_TARGET_GEN_DIR "" CACHE PATH "where target_scenes.hpp was generated")
set(SAMS_TARGET_CPU m4f CACHE STRING "m4f (Cortex-M4F, mps2-an386) or m7 (Cortex-M7, mps2-an500)")
if(SAMS_TARGET_CPU STREQUAL "m4f")
  set(cpu_flags -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard)
elseif(SAMS_TARGET_CPU STREQUAL "m7")
  set(cpu_flags -mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard)
  add_compile_definitions(SAMS_TARGET_M7)
else()
  message(FATAL_ERROR "SAMS_TARGET_CPU=${SAMS_TARGET_CPU}: m4f or m7")
endif()
# Step 3* derives its vertices where it reads them (no work buffer: 18,944 B for these
# capacities); target/CMakeLists.txt sets it for the M7, and for the M4F on request.
option(SAMS_TARGET_STREAMED "build with SAMS_SCAN_STREAMED=1" OFF)
if(SAMS_TARGET_STREAMED)
  add_compile_definitions(SAMS_SCAN_STREAMED=1)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# The production flags of the host build (top-level CMakeLists.txt): -O2, no FMA contraction.
set(CMAKE_CXX_FLAGS_RELEASE "-O2")
set(CMAKE_C_FLAGS_RELEASE "-O2")
# -Wno-psabi: the note that GCC 7.1 changed how spans are passed concerns no mixed-compiler ABI here.
add_compile_options(${cpu_flags} -ffp-contract=off -ffunction-sections -fdata-sections -Wno-psabi
                    $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions> $<$<COMPILE_LANGUAGE:CXX>:-fno-rtti>
                    $<$<COMPILE_LANGUAGE:CXX>:-fno-threadsafe-statics>)
add_link_options(${cpu_flags})

# The integrator's capacities (core/include/sams/capacity.hpp): the scenes' vehicles, 8 points,
# L = 8, 540 sectors. The host build keeps the defaults: capacities change no arithmetic, which
# the bit-for-bit comparison with the host shows.
add_compile_definitions(SAMS_MAX_SHAPE_POINTS=8 SAMS_MAX_ARC_SEGMENTS=8 SAMS_MAX_SECTORS=540)

set(core ${SAMS_SOURCE_DIR}/core)
file(GLOB core_sources CONFIGURE_DEPENDS ${core}/src/*.cpp)
add_library(sams_core STATIC ${core_sources})
target_include_directories(sams_core PUBLIC ${core}/include)
target_compile_options(sams_core PRIVATE
  -Wall -Wextra -Wconversion -Wdouble-promotion -Wswitch-enum -Wshadow -Werror
  -fstack-usage -fcallgraph-info=su)

add_executable(fixed_scenes.elf ${SAMS_SOURCE_DIR}/target/fixed_scenes.cpp ${SAMS_SOURCE_DIR}/target/startup.cpp)
target_include_directories(fixed_scenes.elf PRIVATE ${SAMS_SOURCE_DIR}/target ${SAMS_TARGET_GEN_DIR})
target_compile_options(fixed_scenes.elf PRIVATE -Wall -Wextra -Werror -fstack-usage -fcallgraph-info=su)
target_link_libraries(fixed_scenes.elf PRIVATE sams_core m)
target_link_options(fixed_scenes.elf PRIVATE
  --specs=nano.specs --specs=nosys.specs -nostartfiles
  -T ${SAMS_SOURCE_DIR}/target/mps2.ld -Wl,--gc-sections -Wl,-Map=${CMAKE_BINARY_DIR}/fixed_scenes.map)
set_target_properties(fixed_scenes.elf PROPERTIES LINK_DEPENDS ${SAMS_SOURCE_DIR}/target/mps2.ld)
