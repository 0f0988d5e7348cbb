# Google Benchmark programs: performance is measured here, never by timed unit tests. One line per program.
find_package(benchmark REQUIRED)
add_executable(bench_steering bench_steering.cpp)
target_link_libraries(bench_steering PRIVATE porter_planner benchmark::benchmark)
add_executable(bench_ik bench_ik.cpp)
target_link_libraries(bench_ik PRIVATE porter_animation benchmark::benchmark)
add_executable(porter_bench_collision bench_collision.cpp)
target_link_libraries(porter_bench_collision PRIVATE porter_core benchmark::benchmark)
