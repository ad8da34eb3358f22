add_executable(bench_photosphere PhotosphereBench.cpp)
target_link_libraries(bench_photosphere PRIVATE scorpion_sweep_frames opencv_stitching
                      scorpion_warnings)
target_compile_definitions(bench_photosphere PRIVATE
                           SCORPION_ARTIFACTS_DIR="${CMAKE_BINARY_DIR}/artifacts")
