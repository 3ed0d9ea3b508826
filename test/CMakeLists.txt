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
