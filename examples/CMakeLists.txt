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

# Renka::compiled holds the run for Surface_mesh<Epick::Point_3> compiled once:
# the two examples on such a mesh link it and compile in a few seconds; the one
# on a Polyhedron_3 instantiates the run itself from the header-only Renka::Renka.
if(TARGET Renka::compiled)
  set(renka_for_surface_mesh Renka::compiled)
else()
  set(renka_for_surface_mesh Renka::Renka)
endif()
foreach(example basic_smoothing remeshing_pipeline)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE ${renka_for_surface_mesh})
endforeach()
add_executable(polyhedron_densities polyhedron_densities.cpp)
target_link_libraries(polyhedron_densities PRIVATE Renka::Renka)
# the first example once more, header-only, for the tests to compare the two
option(RENKA_EXAMPLES_HEADER_ONLY_TWIN "Also build basic_smoothing header-only (basic_smoothing_header_only)" OFF)
if(RENKA_EXAMPLES_HEADER_ONLY_TWIN)
  add_executable(basic_smoothing_header_only basic_smoothing.cpp)
  target_link_libraries(basic_smoothing_header_only PRIVATE Renka::Renka)
endif()
