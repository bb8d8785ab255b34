# A C project (no C++ enabled) that links the installed core with the C driver:
#   cmake -S examples/c-firmware -B out -DCMAKE_PREFIX_PATH=<prefix of cmake --install>
# The same without CMake: cc -std=c99 demo_zone.c host_main.c $(pkg-config --cflags --libs sams)
cmake_minimum_required(VERSION 3.25)
project(sams_c_firmware LANGUAGES C)

find_package(sams 0.2 CONFIG REQUIRED)

add_executable(c_firmware demo_zone.c host_main.c)
set_target_properties(c_firmware PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
  # The core is a C++ archive, but needs nothing of the C++ runtime: link with the C driver.
  LINKER_LANGUAGE C)
target_compile_options(c_firmware PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(c_firmware PRIVATE sams::core sams::text)  # text: sams_describe
