# Google Benchmark programs: performance is measured here, never by timed unit tests. One line per program.
find_package(benchmark REQUIRED)
add_executable(bench_steering bench_steering.cpp)
target_link_libraries(bench_steering PRIVATE porter_planner benchmark::benchmark)
