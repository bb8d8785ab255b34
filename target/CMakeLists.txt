# The core on its target (issue 17, SPEC TGT-1; target/README.md): the fixed-scene program for
# the host and, when arm-none-eabi-g++ is installed, for Cortex-M4F and Cortex-M7 (an
# ExternalProject each, target/firmware/ with target/arm-none-eabi.cmake); the ctest
# `target.qemu` runs all three and compares every output bit (target/run_target.py).
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# The scenes' inputs as hex-float constants, made by the host from scenes/ (scene_gen.cpp).
add_executable(sams_target_scene_gen scene_gen.cpp)
target_link_libraries(sams_target_scene_gen PRIVATE sams_demo_vehicle)
target_include_directories(sams_target_scene_gen PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/gen)
add_custom_command(OUTPUT ${gen_dir}/target_scenes.hpp
                   COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_dir}
                   COMMAND sams_target_scene_gen ${gen_dir}/target_scenes.hpp
                   DEPENDS sams_target_scene_gen
                   COMMENT "target: the fixed scenes' inputs (target_scenes.hpp)")
add_custom_target(sams_target_scenes DEPENDS ${gen_dir}/target_scenes.hpp)

# The same program on the host, against the host's sams_core.
add_executable(sams_fixed_scenes fixed_scenes.cpp host_board.cpp ${gen_dir}/target_scenes.hpp)
target_link_libraries(sams_fixed_scenes PRIVATE sams_core)
target_include_directories(sams_fixed_scenes PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${gen_dir})
target_compile_options(sams_fixed_scenes PRIVATE -Wall -Wextra -Werror)

# The Arm images: only where the cross compiler and QEMU are; otherwise the test says it is
# skipped (exit 77), it does not pass.
option(SAMS_TARGET_IMAGES "Build the Arm images of target/ when arm-none-eabi-g++ is installed" ON)
find_program(SAMS_ARM_CXX arm-none-eabi-g++)
find_program(SAMS_QEMU_ARM qemu-system-arm)
set(images "")
if(NOT SAMS_TARGET_IMAGES)
  set(arm_state --skip "the Arm images are switched off (-DSAMS_TARGET_IMAGES=OFF)")
elseif(SAMS_ARM_CXX)
  include(ExternalProject)
  # No compiler launcher (ccache): a cached object comes without the -fstack-usage and
  # -fcallgraph-info files beside it, and stack_bound.py would find no call graph.
  # The M7 streams step 3*'s vertices (SAMS_SCAN_STREAMED, no work buffer); the M4F keeps the
  # buffer for its float filter unless this asks it to stream too (the Wide sweep in software).
  option(SAMS_TARGET_M4F_STREAMED "build the Cortex-M4F image with SAMS_SCAN_STREAMED=1" OFF)
  set(streamed_m4f ${SAMS_TARGET_M4F_STREAMED})
  set(streamed_m7 ON)
  foreach(cpu m4f m7)
    ExternalProject_Add(sams_target_${cpu}
      SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/firmware
      BINARY_DIR ${CMAKE_CURRENT_BINARY_DIR}/${cpu}
      CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${CMAKE_CURRENT_SOURCE_DIR}/arm-none-eabi.cmake
                 -DCMAKE_BUILD_TYPE=Release
                 -DSAMS_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DSAMS_TARGET_GEN_DIR=${gen_dir}
                 -DSAMS_TARGET_CPU=${cpu}
                 -DSAMS_TARGET_STREAMED=${streamed_${cpu}}
      INSTALL_COMMAND ""
      # The sub-build tracks the core's sources itself; run it on every build so that it does.
      BUILD_ALWAYS ON
      DEPENDS sams_target_scenes)
    list(APPEND images sams_target_${cpu})
  endforeach()
  set(arm_state "")
else()
  set(arm_state --skip "arm-none-eabi-g++ not found (install gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib: scripts/deps.sh)")
endif()
if(NOT SAMS_QEMU_ARM AND NOT arm_state)
  set(arm_state --skip "qemu-system-arm not found (install qemu-system-arm: scripts/deps.sh)")
endif()
# One target for everything the test runs: cmake --build <build> --target sams_target
add_custom_target(sams_target DEPENDS sams_fixed_scenes ${images})

add_test(NAME target.qemu
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_target.py
                 --build ${PROJECT_BINARY_DIR} --out ${CMAKE_CURRENT_BINARY_DIR}
                 --host $<TARGET_FILE:sams_fixed_scenes> --qemu "${SAMS_QEMU_ARM}" ${arm_state})
set_tests_properties(target.qemu PROPERTIES LABELS "target;REQ:TGT-1" SKIP_RETURN_CODE 77 TIMEOUT 600
                     RESOURCE_LOCK sams_target_report)
# Where double is software (M4F) the cycle's square roots and divisions are the core's integer
# ones (docs/soft-double.md), never newlib's bit-by-bit sqrt: a build that lost kWideInSoftware
# would still be bit-identical, only slower, so this looks at what runs.
add_test(NAME target.soft_double_paths
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/profile.py
                 ${CMAKE_CURRENT_BINARY_DIR}/m4f/fixed_scenes.elf --machine mps2-an386 --qemu "${SAMS_QEMU_ARM}"
                 --under "compute_zone<" --top 10 --expect sqrt_in_integers --expect div_in_integers
                 --expect-absent __ieee754_sqrt ${arm_state})
set_tests_properties(target.soft_double_paths PROPERTIES LABELS "target;REQ:TGT-1" SKIP_RETURN_CODE 77
                     TIMEOUT 600 DEPENDS target.qemu RESOURCE_LOCK sams_target_report)
