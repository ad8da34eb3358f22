# scorpion_image: what a frame is and what is seen in it (intrinsics, frame identity,
# detections, an I420 view, a frame as detectors see it), shared by the simulator's cameras,
# media and perception.
add_library(scorpion_image STATIC CameraIntrinsics.cpp Frame.cpp Undistorter.cpp)
target_include_directories(scorpion_image PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(scorpion_image SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(scorpion_image PUBLIC scorpion_vehicle ${OpenCV_LIBS}
                      PRIVATE scorpion_warnings)
