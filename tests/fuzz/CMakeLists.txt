# libFuzzer targets (Debian's clang-14 and libfuzzer-14-dev; the `fuzz` preset): each compiles
# only the sources it parses, with -fsanitize=fuzzer,address,undefined, and its seeds are in
# tests/fuzz/<target>/. ctest runs each for SCORPION_FUZZ_SECONDS (20 s) from the seeds; new
# inputs go to the build folder, never into the checkout. Longer runs: docs/benchmarks.md.
set(SCORPION_FUZZ_SECONDS 20 CACHE STRING "seconds each fuzz target runs under ctest")
set(SCORPION_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
                        -fno-omit-frame-pointer)

function(scorpion_add_fuzzer name)
  set(target fuzz_${name})
  add_executable(${target} ${ARGN})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${target} PRIVATE ${SCORPION_FUZZ_FLAGS})
  target_link_options(${target} PRIVATE ${SCORPION_FUZZ_FLAGS})
  target_link_libraries(${target} PRIVATE scorpion_warnings nlohmann_json::nlohmann_json)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
  file(MAKE_DIRECTORY ${work} ${CMAKE_CURRENT_BINARY_DIR}/crashes)
  add_test(NAME fuzz.${name}
           COMMAND ${target} -max_total_time=${SCORPION_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=1024
                   -print_final_stats=1 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/crashes/${name}-
                   ${work} ${CMAKE_CURRENT_SOURCE_DIR}/${name})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 300)
endfunction()

scorpion_add_fuzzer(client_message ClientMessageFuzz.cpp ${PROJECT_SOURCE_DIR}/proto/ClientMessages.cpp
                    ${PROJECT_SOURCE_DIR}/proto/FieldReader.cpp
                    ${PROJECT_SOURCE_DIR}/vehicle/control/ControlMode.cpp)
scorpion_add_fuzzer(mavlink_frame MavlinkFrameFuzz.cpp ${PROJECT_SOURCE_DIR}/vehicle/mavlink/FrameParser.cpp
                    ${PROJECT_SOURCE_DIR}/vehicle/mavlink/Frame.cpp
                    ${PROJECT_SOURCE_DIR}/vehicle/mavlink/Message.cpp
                    ${PROJECT_SOURCE_DIR}/vehicle/mavlink/MessageTable.cpp)
