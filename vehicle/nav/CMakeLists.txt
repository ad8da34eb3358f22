target_sources(scorpion_vehicle PRIVATE NavEstimator.cpp)

# scorpion_visual_nav: visual odometry over the seabed (OpenCV), a library beside the control
# path as the other OpenCV users are; its measurements reach NavEstimator as plain numbers.
find_package(OpenCV 4.6 REQUIRED COMPONENTS calib3d)
add_library(scorpion_visual_nav STATIC VisualOdometry.cpp)
target_link_libraries(scorpion_visual_nav PUBLIC scorpion_image opencv_calib3d
                      PRIVATE scorpion_warnings)
