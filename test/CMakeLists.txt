find_package(GTest REQUIRED)
include(GoogleTest)

# Few translation units: CGAL headers compile slowly.
add_executable(renka_tests
  test_units.cpp
  test_smoothing.cpp)
target_include_directories(renka_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(renka_tests PRIVATE ${RENKA_LIBRARY} GTest::gtest GTest::gtest_main)
target_compile_options(renka_tests PRIVATE ${RENKA_WARNING_FLAGS})
target_compile_definitions(renka_tests PRIVATE
  RENKA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RENKA_DATA_DIR="${RENKA_DATA_DIR}")
gtest_discover_tests(renka_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

if(RENKA_BUILD_TOOLS)
  add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:renka-smooth>
           ${CMAKE_CURRENT_SOURCE_DIR}/data $<TARGET_FILE:renka-render>)
endif()

# The installed package, used by a downstream project: examples/ built against
# `cmake --install` of this build, each example run (needs the tools built,
# since they are installed too).
if(RENKA_BUILD_TOOLS)
  add_test(NAME examples_downstream
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/examples_downstream
                   -DMESH=${CMAKE_CURRENT_SOURCE_DIR}/data/sphere162.off
                   -DCAD_MESH=${RENKA_DATA_DIR}/fandisk.off
                   -DPYTHON=$<$<BOOL:${RENKA_PYTHON_MODULE}>:${Python3_EXECUTABLE}>
                   -DPYTHON_DIR=${RENKA_PYTHON_INSTALL_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/examples.cmake)
  set_tests_properties(examples_downstream PROPERTIES TIMEOUT 900)
endif()

# What the library refuses at compile time (static_assert with a message), and
# the control that the same call with a kernel it serves compiles.
# CGAL's include folders, with the generator expressions CGAL's target carries
set(RENKA_COMPILE_CHECK ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only -I${PROJECT_SOURCE_DIR}/include
    "-I$<JOIN:$<TARGET_PROPERTY:CGAL::CGAL,INTERFACE_INCLUDE_DIRECTORIES>,;-I>")
foreach(case epeck_points geom_traits_not_a_kernel float_points const_mesh bool_count)
  add_test(NAME compile_refuses_${case}
           COMMAND ${RENKA_COMPILE_CHECK} ${CMAKE_CURRENT_SOURCE_DIR}/compile_checks/${case}.cpp COMMAND_EXPAND_LISTS)
  set_tests_properties(compile_refuses_${case} PROPERTIES
                       PASS_REGULAR_EXPRESSION "static assertion failed: Renka::smooth_mesh")
endforeach()
add_test(NAME compile_refuses_categorize_const_mesh
         COMMAND ${RENKA_COMPILE_CHECK} ${CMAKE_CURRENT_SOURCE_DIR}/compile_checks/categorize_const_mesh.cpp
                 COMMAND_EXPAND_LISTS)
set_tests_properties(compile_refuses_categorize_const_mesh PROPERTIES
                     PASS_REGULAR_EXPRESSION "static assertion failed: Renka::categorize_vertices needs a mesh")
foreach(case geom_traits_epick smooth_mesh_without_triangulation)
  add_test(NAME compile_accepts_${case}
           COMMAND ${RENKA_COMPILE_CHECK} ${CMAKE_CURRENT_SOURCE_DIR}/compile_checks/${case}.cpp COMMAND_EXPAND_LISTS)
endforeach()

# A client built without NDEBUG (CGAL's assertions on): the feature-size
# density on a CAD part throws nothing (a flat cell's circumcentre raised)
add_test(NAME debug_build_feature_size
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/debug_build/run.sh
                 ${CMAKE_CXX_COMPILER} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/debug_build/feature_size_with_assertions.cpp
                 ${CMAKE_CURRENT_BINARY_DIR}/feature_size_with_assertions ${RENKA_DATA_DIR}/fandisk.off
                 "-I$<JOIN:$<TARGET_PROPERTY:CGAL::CGAL,INTERFACE_INCLUDE_DIRECTORIES>,;-I>"
         COMMAND_EXPAND_LISTS)
set_tests_properties(debug_build_feature_size PROPERTIES TIMEOUT 600)

# -Wall -Wextra -Wshadow clean, with and without TBB (test/warnings.sh)
add_test(NAME no_warnings COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/warnings.sh ${CMAKE_CXX_COMPILER} ${PROJECT_SOURCE_DIR})

# The reference documentation (doc/Doxyfile) builds with no warning
find_program(RENKA_DOXYGEN doxygen)
if(RENKA_DOXYGEN)
  add_test(NAME reference_docs
           COMMAND ${CMAKE_COMMAND} -E env RENKA_DOC_OUT=${PROJECT_BINARY_DIR}/doc ${RENKA_DOXYGEN} doc/Doxyfile
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
else()
  message(STATUS "doxygen not found: the reference_docs test is left out")
endif()

# The Python module: pytest on build/python, compared with the tool when it is built.
if(RENKA_PYTHON_MODULE)
  set(RENKA_TOOL_FOR_PYTHON "")
  if(RENKA_BUILD_TOOLS)
    set(RENKA_TOOL_FOR_PYTHON $<TARGET_FILE:renka-smooth>)
  endif()
  add_test(NAME python
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_BINARY_DIR}/python PYTHONDONTWRITEBYTECODE=1
                   RENKA_SOURCE_DIR=${PROJECT_SOURCE_DIR} RENKA_DATA_DIR=${RENKA_DATA_DIR}
                   RENKA_SMOOTH=${RENKA_TOOL_FOR_PYTHON}
                   ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python PROPERTIES TIMEOUT 600)
endif()
