# Benchmarks: never run by the tests. Build with -DRENKA_BUILD_BENCHMARKS=ON.
add_executable(sweep_benchmark sweep_benchmark.cpp)
target_include_directories(sweep_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/test)
target_link_libraries(sweep_benchmark PRIVATE Renka::Renka)

add_executable(density_benchmark density_benchmark.cpp)
target_include_directories(density_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/test)
target_link_libraries(density_benchmark PRIVATE Renka::Renka)
