# Driver of the examples' ctest cases (examples/CMakeLists.txt): cmake -DMODE=... -P consumer_test.cmake
#   MODE=install                 BUILD: the core's build tree; PREFIX is emptied, then installed into.
#   MODE=cmake-consumer          SOURCE, WORK, GENERATOR, CXX_COMPILER: configure, build and run the C++
#                                consumer against PREFIX.
#   MODE=c-firmware              SOURCE, WORK, GENERATOR, C_COMPILER: the same for the C consumer
#                                (a C-only CMake project), then nm -u: nothing of the C++ runtime.
#   MODE=c-firmware-pkg-config   the C consumer built by one C-driver command with pkg-config.
# With SAMS (the sams command) and CONFIG, the consumer's output must equal `sams zone` field by
# field, as text: both print %.9g, which gives every float32 its own text (equal text = equal bits).
cmake_minimum_required(VERSION 3.25)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    list(JOIN ARGN " " line)
    message(FATAL_ERROR "failed (${rc}): ${line}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

if(MODE STREQUAL "install")
  file(REMOVE_RECURSE ${PREFIX})
  run(${CMAKE_COMMAND} --install ${BUILD} --prefix ${PREFIX} --component core)
  foreach(pattern lib*/cmake/sams/samsConfig.cmake lib*/cmake/sams/samsConfigVersion.cmake
                  lib*/pkgconfig/sams.pc lib*/libsams_core.a include/sams/sams.h include/sams/version.h
                  include/sams/pipeline.hpp)
    file(GLOB found ${PREFIX}/${pattern})
    if(NOT found)
      message(FATAL_ERROR "cmake --install put no ${pattern} under ${PREFIX}")
    endif()
  endforeach()
  file(GLOB_RECURSE installed RELATIVE ${PREFIX} ${PREFIX}/*)
  list(LENGTH installed count)
  message(STATUS "${count} files installed under ${PREFIX}")
  return()
endif()

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
if(MODE STREQUAL "c-firmware-pkg-config")
  file(GLOB pc_dir ${PREFIX}/lib*/pkgconfig)
  run(${CMAKE_COMMAND} -E env PKG_CONFIG_PATH=${pc_dir} pkg-config --cflags --libs sams)
  separate_arguments(pc_flags UNIX_COMMAND "${out}")
  set(executable ${WORK}/c_firmware)
  set(command ${C_COMPILER} -std=c99 -O2 -Wall -Wextra -Wpedantic -Werror ${SOURCE}/demo_zone.c
              ${SOURCE}/host_main.c ${pc_flags} -o ${executable})
  list(JOIN command " " line)
  message(STATUS "compile and link: ${line}")
  run(${command})
else()
  if(MODE STREQUAL "cmake-consumer")
    set(compiler -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
    set(executable ${WORK}/demo_zone)
  else()
    set(compiler -DCMAKE_C_COMPILER=${C_COMPILER})
    set(executable ${WORK}/c_firmware)
  endif()
  run(${CMAKE_COMMAND} -S ${SOURCE} -B ${WORK} -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release
      -DCMAKE_PREFIX_PATH=${PREFIX} ${compiler})
  run(${CMAKE_COMMAND} --build ${WORK} --verbose)
  string(REGEX MATCH "[^\n]* -o [^\n]*(demo_zone|c_firmware) [^\n]*" link_line "${out}")
  message(STATUS "link: ${link_line}")
endif()

if(MODE MATCHES "^c-firmware")
  # Linked with the C driver, the program needs nothing of libstdc++ or the C++ ABI library.
  find_program(NM nm REQUIRED)
  find_program(OBJDUMP objdump REQUIRED)
  run(${NM} -u ${executable})
  message(STATUS "nm -u ${executable}:\n${out}")
  # A C++ runtime symbol is versioned GLIBCXX or CXXABI, or mangled (_Z...), or one of the ABI
  # library's __cxa_ / __gxx_ functions; glibc's own __cxa_finalize and __cxa_atexit are C.
  string(REGEX REPLACE "__cxa_(finalize|atexit)@GLIBC_" "" symbols "${out}")
  if(symbols MATCHES "(@GLIBCXX|@CXXABI|[ \n]_Z[A-Za-z0-9_]+|__cxa_[a-z_]+|__gxx_[a-z_0-9]+)")
    message(FATAL_ERROR "the C program needs the C++ runtime: ${CMAKE_MATCH_1}")
  endif()
  run(${OBJDUMP} -p ${executable})
  string(REGEX MATCHALL "NEEDED +[^\n]+" needed "${out}")
  message(STATUS "${needed}")
  if(needed MATCHES "libstdc\\+\\+")
    message(FATAL_ERROR "the C program links libstdc++")
  endif()
endif()

run(${executable})
set(consumer "${out}")
string(SUBSTRING "${consumer}" 0 100 head)
message(STATUS "consumer printed: ${head}...")
if(NOT SAMS)
  message(STATUS "no sams command in this build (SAMS_CORE_ONLY): the zone is not compared")
  if(NOT consumer MATCHES "^{\"status\": \"safe\"")
    message(FATAL_ERROR "the consumer did not print a safe zone")
  endif()
  return()
endif()
run(${SAMS} zone --config ${CONFIG} --v 1.96:2.04 --w 0.34:0.66)
set(reference "${out}")
foreach(field status s alpha points buffer_radius scan)
  foreach(side consumer reference)
    # A value is a quoted name or holds no quote; it ends before the next field or the brace.
    if(NOT "${${side}}" MATCHES "\"${field}\": (\"[a-z_]+\"|[^\"]*)")
      message(FATAL_ERROR "${side} output has no field ${field}")
    endif()
    string(REGEX REPLACE "[,} \n]+$" "" ${side}_value "${CMAKE_MATCH_1}")
    if(${side}_value STREQUAL "")
      message(FATAL_ERROR "${side} output has an empty ${field}")
    endif()
  endforeach()
  if(NOT consumer_value STREQUAL reference_value)
    message(FATAL_ERROR "${field} differs from sams zone:\n  consumer:  ${consumer_value}\n  sams zone: ${reference_value}")
  endif()
  string(LENGTH "${reference_value}" length)
  message(STATUS "${field}: equal to sams zone (${length} characters)")
endforeach()
