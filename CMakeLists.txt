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

# Renka::compiled: the same headers, with the run for CGAL::Surface_mesh<Epick::Point_3>
# compiled once (src/compiled_instances.cpp; the end of include/Renka/smooth_mesh.h).
# A program that links it compiles its calls of smooth_mesh on such a mesh in
# about the time of a client of CGAL's tangential_relaxation, where the header-only
# target instantiates the whole run in every program (benchmarks/compile_time.sh).
# The project's own tools, tests and benchmarks link it.
option(RENKA_BUILD_COMPILED "Build the library Renka::compiled" ON)
if(RENKA_BUILD_COMPILED)
  add_library(renka_compiled STATIC src/compiled_instances.cpp)
  add_library(Renka::compiled ALIAS renka_compiled)
  set_target_properties(renka_compiled PROPERTIES EXPORT_NAME compiled OUTPUT_NAME renka
                                                  POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(renka_compiled PUBLIC Renka::Renka)
  target_compile_definitions(renka_compiled PUBLIC RENKA_COMPILED_INSTANCES)
  target_compile_options(renka_compiled PRIVATE ${RENKA_WARNING_FLAGS})
  set(RENKA_LIBRARY Renka::compiled)
else()
  set(RENKA_LIBRARY Renka::Renka)
endif()

if(RENKA_BUILD_TOOLS)
  find_package(nlohmann_json 3 REQUIRED)
  add_executable(renka-smooth src/renka_smooth.cpp)
  target_link_libraries(renka-smooth PRIVATE ${RENKA_LIBRARY} nlohmann_json::nlohmann_json)
  target_compile_options(renka-smooth PRIVATE ${RENKA_WARNING_FLAGS})
  # the tool lands at build/renka-smooth
  set_target_properties(renka-smooth PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  add_executable(renka-render src/renka_render.cpp)
  target_link_libraries(renka-render PRIVATE Renka::Renka)
  target_compile_options(renka-render PRIVATE ${RENKA_WARNING_FLAGS})
  set_target_properties(renka-render PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  install(TARGETS renka-smooth renka-render RUNTIME DESTINATION bin)
endif()

# The Python module renka (src/python): when pybind11, Python's development
# files and nlohmann-json are found. The system interpreter by default, for
# which Debian's python3-numpy and python3-pytest are built (set
# Python3_EXECUTABLE to choose another).
option(RENKA_BUILD_PYTHON "Build the Python module renka" ${RENKA_TOP_LEVEL})
set(RENKA_PYTHON_MODULE OFF)
if(RENKA_BUILD_PYTHON)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG QUIET)
  find_package(nlohmann_json 3 QUIET)
  if(Python3_FOUND AND pybind11_FOUND AND nlohmann_json_FOUND)
    set(RENKA_PYTHON_MODULE ON)
    # NO_EXTRAS: no link-time optimization (a minute of serial linking for nothing measurable)
    pybind11_add_module(renka_python NO_EXTRAS src/python/renka_module.cpp)
    # importable from the build tree: build/python/renka
    set_target_properties(renka_python PROPERTIES OUTPUT_NAME _renka
      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/renka)
    target_link_libraries(renka_python PRIVATE ${RENKA_LIBRARY} nlohmann_json::nlohmann_json)
    target_compile_options(renka_python PRIVATE ${RENKA_WARNING_FLAGS})
    set(RENKA_PYTHON_FILES __init__.py __init__.pyi py.typed)
    foreach(f ${RENKA_PYTHON_FILES})
      configure_file(src/python/renka/${f} ${CMAKE_BINARY_DIR}/python/renka/${f} COPYONLY)
    endforeach()
    # the interpreter's own folder for packages, relative to the prefix
    # (lib/python3.11/dist-packages on Debian, which /usr/local holds on sys.path)
    execute_process(COMMAND ${Python3_EXECUTABLE} -c
      "import sysconfig; p = sysconfig.get_path('platlib', vars={'base': '', 'platbase': ''}); print(p[p.find('lib/'):])"
      OUTPUT_VARIABLE RENKA_PYTHON_PACKAGES OUTPUT_STRIP_TRAILING_WHITESPACE)
    set(RENKA_PYTHON_INSTALL_DIR "${RENKA_PYTHON_PACKAGES}" CACHE STRING
      "Where cmake --install puts the package renka, relative to the prefix")
    install(TARGETS renka_python LIBRARY DESTINATION ${RENKA_PYTHON_INSTALL_DIR}/renka)
    list(TRANSFORM RENKA_PYTHON_FILES PREPEND src/python/renka/)
    install(FILES ${RENKA_PYTHON_FILES} DESTINATION ${RENKA_PYTHON_INSTALL_DIR}/renka)
  else()
    message(STATUS "Renka: no Python module (it needs pybind11, Python 3's development files and nlohmann-json)")
  endif()
endif()

if(RENKA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()

if(RENKA_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# Installation: headers + a CMake package exporting Renka::Renka (and Renka::compiled).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY include/Renka DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS Renka EXPORT RenkaTargets)
if(RENKA_BUILD_COMPILED)
  install(TARGETS renka_compiled EXPORT RenkaTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
endif()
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
