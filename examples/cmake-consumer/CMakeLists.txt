# A C++ project that uses the installed core: configure with
#   cmake -S examples/cmake-consumer -B out -DCMAKE_PREFIX_PATH=<prefix of cmake --install>
cmake_minimum_required(VERSION 3.25)
project(sams_cmake_consumer LANGUAGES CXX)

find_package(sams 0.2 CONFIG REQUIRED)

add_executable(demo_zone main.cpp)
target_compile_features(demo_zone PRIVATE cxx_std_20)
target_link_libraries(demo_zone PRIVATE sams::core sams::text)  # text: sams::describe
