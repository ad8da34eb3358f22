add_executable(bench_visual_odometry VisualOdometryBench.cpp)
target_link_libraries(bench_visual_odometry PRIVATE scorpion_visual_nav scorpion_sim_render
                      scorpion_warnings)
