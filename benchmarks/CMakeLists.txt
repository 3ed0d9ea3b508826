# Benchmarks: never run by the tests. Build with -DRENKA_BUILD_BENCHMARKS=ON.
add_executable(sweep_benchmark sweep_benchmark.cpp)
target_include_directories(sweep_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/test)
target_link_libraries(sweep_benchmark PRIVATE ${RENKA_LIBRARY})

add_executable(scale_benchmark scale_benchmark.cpp)
target_include_directories(scale_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/test)
target_link_libraries(scale_benchmark PRIVATE ${RENKA_LIBRARY})

add_executable(density_benchmark density_benchmark.cpp)
target_include_directories(density_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/test)
target_link_libraries(density_benchmark PRIVATE ${RENKA_LIBRARY})

# the harness behind benchmarks/run
find_package(nlohmann_json 3 REQUIRED)
add_executable(renka-harness harness.cpp)
target_include_directories(renka-harness PRIVATE ${PROJECT_SOURCE_DIR}/test)
target_link_libraries(renka-harness PRIVATE ${RENKA_LIBRARY} nlohmann_json::nlohmann_json)
find_package(Ceres QUIET)
if(Ceres_FOUND)
  # CGAL's area smoothing needs Ceres
  target_compile_definitions(renka-harness PRIVATE CGAL_PMP_USE_CERES_SOLVER)
  target_link_libraries(renka-harness PRIVATE Ceres::ceres)
endif()
set_target_properties(renka-harness PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# CGAL's smoothers on one mesh, for benchmarks/shape_table.sh
add_executable(renka-peers peers.cpp)
target_include_directories(renka-peers PRIVATE ${PROJECT_SOURCE_DIR}/test)
target_link_libraries(renka-peers PRIVATE ${RENKA_LIBRARY})
if(Ceres_FOUND)
  target_compile_definitions(renka-peers PRIVATE CGAL_PMP_USE_CERES_SOLVER)
  target_link_libraries(renka-peers PRIVATE Ceres::ceres)
endif()
set_target_properties(renka-peers PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
