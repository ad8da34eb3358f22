find_package(GTest REQUIRED)
include(GoogleTest)

# Sanitizer settings for every test: LeakSanitizer skips the blocks GLib allocates once per
# process (tests/support/lsan.supp); test programs also carry them built in
# (support/LsanSuppressions.cpp), since test discovery runs them without this environment.
set(SCORPION_TEST_ENV
    "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1"
    "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/support/lsan.supp"
    "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
add_library(scorpion_lsan_suppressions OBJECT support/LsanSuppressions.cpp)
target_link_libraries(scorpion_lsan_suppressions PRIVATE scorpion_warnings)
# The zero-heap tests' counting operator new, linked into the programs that check it.
# A yaw sweep rendered by the simulator's camera with the truth of each frame (photosphere tests
# and bench).
add_library(scorpion_sweep_frames STATIC support/SweepFrames.cpp)
target_link_libraries(scorpion_sweep_frames PUBLIC scorpion_photosphere scorpion_sim_render
                      PRIVATE scorpion_warnings)
add_library(scorpion_heap_counter OBJECT support/HeapCounter.cpp)
target_include_directories(scorpion_heap_counter PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(scorpion_heap_counter PRIVATE scorpion_warnings)

# One GoogleTest executable per source folder: scorpion_add_unit_test(<area> <sources...>),
# area dotted as the folder under vehicle/ (media.capture) or server/ (server.webrtc).
function(scorpion_add_unit_test area)
  string(REPLACE "." "_" target "unit_${area}")
  add_executable(${target} ${ARGN})
  target_link_libraries(${target} PRIVATE GTest::gtest_main scorpion_warnings ${SCORPION_UNIT_LIBS}
                        scorpion_lsan_suppressions)
  gtest_discover_tests(${target} TEST_PREFIX "unit.${area}." DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS unit ENVIRONMENT "${SCORPION_TEST_ENV}")
endfunction()

add_subdirectory(unit)
add_subdirectory(integration)
add_subdirectory(browser)
add_subdirectory(bench)

# Standing checks on the source tree itself.
add_test(NAME checks.clang_format COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/checks/clang-format.sh
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(checks.clang_format PROPERTIES LABELS check)
# clang-tidy over our translation units, from this build's compile_commands.json (minutes: it
# parses the Beast/GStreamer/Eigen headers of every file).
add_test(NAME checks.clang_tidy COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/checks/clang-tidy.sh ${CMAKE_BINARY_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# Two clang-tidy processes fill both cores for minutes: never beside a browser test, whose
# timing (screen vs GET /state, input rate) would starve.
set_tests_properties(checks.clang_tidy PROPERTIES LABELS check TIMEOUT 1800 RESOURCE_LOCK chromium)
