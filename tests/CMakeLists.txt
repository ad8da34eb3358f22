find_package(GTest REQUIRED)
include(GoogleTest)

# One GoogleTest executable per area: scorpion_add_unit_test(<area> <sources...>).
function(scorpion_add_unit_test area)
  set(target unit_${area})
  add_executable(${target} ${ARGN})
  target_link_libraries(${target} PRIVATE GTest::gtest_main scorpion_warnings ${SCORPION_UNIT_LIBS})
  gtest_discover_tests(${target} TEST_PREFIX "unit.${area}." DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS unit)
endfunction()

add_subdirectory(unit)
add_subdirectory(integration)
add_subdirectory(browser)
add_subdirectory(bench)

# Standing checks on the source tree itself.
add_test(NAME checks.clang_format COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/checks/clang-format.sh
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(checks.clang_format PROPERTIES LABELS check)
