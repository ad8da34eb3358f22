# Benchmark programs: they print figures (recorded in docs/benchmarks.md); they are not tests.
add_subdirectory(control)
add_subdirectory(allocation)
add_subdirectory(stationkeeping)
add_subdirectory(vision)
add_subdirectory(video)
add_subdirectory(webrtc)
