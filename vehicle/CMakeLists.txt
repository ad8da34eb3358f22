# scorpion_vehicle: everything about the vehicle, no networking. Each area adds its
# sources in its own CMakeLists.txt so that areas can grow independently.
add_library(scorpion_vehicle STATIC)
target_include_directories(scorpion_vehicle PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(scorpion_vehicle PUBLIC Eigen3::Eigen Threads::Threads
                      PRIVATE scorpion_warnings)

add_subdirectory(core)
add_subdirectory(allocation)
add_subdirectory(sim)
add_subdirectory(nav)
add_subdirectory(control)
add_subdirectory(safety)
add_subdirectory(backend)
add_subdirectory(mavlink)
add_subdirectory(rig)
add_subdirectory(sensors)
add_subdirectory(sim/devices)
add_subdirectory(manipulator)
add_subdirectory(manipulator/hw)
add_subdirectory(sim/arm)

# Frames, the simulator's cameras, perception and media (OpenCV, GStreamer) are libraries
# beside, not inside, scorpion_vehicle, so the control loop and its tests never link a codec.
add_subdirectory(image)
add_subdirectory(calibration)
add_subdirectory(measure)
add_subdirectory(photosphere)
add_subdirectory(perception)
add_subdirectory(sim/render)
add_subdirectory(sim/camera)
add_subdirectory(sim/dataset)
add_subdirectory(media)
add_subdirectory(scenario)
