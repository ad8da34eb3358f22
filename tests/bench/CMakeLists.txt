# Benchmark programs: they print figures (recorded in docs/benchmarks.md); they are not tests.
add_subdirectory(vehicle/control)
add_subdirectory(vehicle/allocation)
add_subdirectory(vehicle/scenario)
add_subdirectory(vehicle/sim/render)
add_subdirectory(vehicle/perception)
add_subdirectory(server/video)
add_subdirectory(server/webrtc)
add_subdirectory(server/auth)
