# Benchmarks (Google Benchmark): not tests. Run build/bin/sams_benchmark; for instruction counts
# run `sams bench` under callgrind with two cycle counts and take the difference.
find_package(benchmark REQUIRED)
add_executable(sams_benchmark bench_zone.cpp)
target_link_libraries(sams_benchmark PRIVATE sams_core sams_demo_vehicle benchmark::benchmark)
target_include_directories(sams_benchmark PRIVATE ${PROJECT_SOURCE_DIR})
