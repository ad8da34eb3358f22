scorpion_add_unit_test(image CameraIntrinsicsTest.cpp FrameTest.cpp)
# OpenCV's own projection is the reference the lens model is checked against.
find_package(OpenCV 4.6 REQUIRED COMPONENTS calib3d)
target_link_libraries(unit_image PRIVATE opencv_calib3d)
