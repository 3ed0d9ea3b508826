find_package(GTest REQUIRED)
include(GoogleTest)

# Few translation units: CGAL headers compile slowly.
add_executable(renka_tests
  test_units.cpp
  test_smoothing.cpp)
target_include_directories(renka_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(renka_tests PRIVATE Renka::Renka GTest::gtest GTest::gtest_main)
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
                   -DCAD_MESH=${RENKA_DATA_DIR}/fandisk.off -P ${CMAKE_CURRENT_SOURCE_DIR}/examples.cmake)
  set_tests_properties(examples_downstream PROPERTIES TIMEOUT 900)
endif()
