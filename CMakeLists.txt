cmake_minimum_required(VERSION 3.16)
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/include/Renka/version.h RENKA_VERSION_LINE REGEX "define RENKA_VERSION \"")
string(REGEX REPLACE ".*\"([0-9.]+)\".*" "\\1" RENKA_VERSION_STRING "${RENKA_VERSION_LINE}")
project(Renka VERSION ${RENKA_VERSION_STRING} LANGUAGES CXX)

# the tools and tests by default only when this is the top-level project (not
# when another project adds it with add_subdirectory or FetchContent)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  set(RENKA_TOP_LEVEL ON)
else()
  set(RENKA_TOP_LEVEL OFF)
endif()
option(RENKA_BUILD_TOOLS "Build the renka-smooth and renka-render command-line tools" ${RENKA_TOP_LEVEL})
option(RENKA_BUILD_TESTS "Build the test suite" ${RENKA_TOP_LEVEL})
option(RENKA_BUILD_BENCHMARKS "Build the benchmarks" OFF)
option(RENKA_SANITIZE "Build tools and tests with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(RENKA_CCACHE ccache)
if(RENKA_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${RENKA_CCACHE}")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(RENKA_SANITIZE)
  # every target of this build: the tools, the tests, the benchmarks
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# our own targets build with these warnings (test/warnings.sh keeps them at zero)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(RENKA_WARNING_FLAGS -Wall -Wextra -Wshadow)
endif()
# CGAL warns about non-Release builds; the project has none of its own to add
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)

find_package(CGAL 5.5 REQUIRED)

# CGAL's test meshes from Debian's libcgal-demo, unpacked by scripts/fetch-data.sh
set(RENKA_DATA_DIR "$ENV{HOME}/.cache/renka/meshes" CACHE PATH "Folder holding CGAL's data/meshes/*.off")

# The header-only library.
add_library(Renka INTERFACE)
add_library(Renka::Renka ALIAS Renka)
target_include_directories(Renka INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(Renka INTERFACE CGAL::CGAL)
# TBB for the multicolour sweeps (number_of_threads); optional
find_package(TBB QUIET)
if(TBB_FOUND)
  include(CGAL_TBB_support)
  target_link_libraries(Renka INTERFACE CGAL::TBB_support)
endif()
target_compile_features(Renka INTERFACE cxx_std_17)

if(RENKA_BUILD_TOOLS)
  find_package(nlohmann_json 3 REQUIRED)
  add_executable(renka-smooth src/renka_smooth.cpp)
  target_link_libraries(renka-smooth PRIVATE Renka::Renka nlohmann_json::nlohmann_json)
  target_compile_options(renka-smooth PRIVATE ${RENKA_WARNING_FLAGS})
  # the tool lands at build/renka-smooth
  set_target_properties(renka-smooth PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  add_executable(renka-render src/renka_render.cpp)
  target_link_libraries(renka-render PRIVATE Renka::Renka)
  target_compile_options(renka-render PRIVATE ${RENKA_WARNING_FLAGS})
  set_target_properties(renka-render PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  install(TARGETS renka-smooth renka-render RUNTIME DESTINATION bin)
endif()

if(RENKA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()

if(RENKA_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# Installation: headers + a CMake package exporting Renka::Renka.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY include/Renka DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS Renka EXPORT RenkaTargets)
install(EXPORT RenkaTargets NAMESPACE Renka:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Renka)
# the package finds what the exported target links: CGAL, and TBB when this
# build used it (CGAL::TBB_support comes from CGAL's CGAL_TBB_support module)
if(TBB_FOUND)
  set(RENKA_WITH_TBB ON)
else()
  set(RENKA_WITH_TBB OFF)
endif()
configure_package_config_file(${CMAKE_CURRENT_SOURCE_DIR}/cmake/RenkaConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/RenkaConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Renka)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/RenkaConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/RenkaConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/RenkaConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Renka)
