# Examples of Renka::smooth_mesh, built as a downstream project against an
# installed Renka (cmake --install build --prefix PREFIX):
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build-examples
# The test suite builds and runs them this way (test/examples.cmake).
cmake_minimum_required(VERSION 3.16)
project(Renka_examples LANGUAGES CXX)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_program(RENKA_CCACHE ccache)
if(RENKA_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${RENKA_CCACHE}")
endif()

find_package(Renka 0.1 REQUIRED)

foreach(example basic_smoothing remeshing_pipeline polyhedron_densities)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE Renka::Renka)
endforeach()
