# scorpion_calibration: camera calibration from chessboard views (OpenCV's calib3d) and the
# calibration files (OpenCV YAML) the cameras publish once they exist.
find_package(OpenCV 4.6 REQUIRED COMPONENTS calib3d)
add_library(scorpion_calibration STATIC BoardSpec.cpp ChessboardCalibrator.cpp CalibrationFile.cpp)
target_link_libraries(scorpion_calibration PUBLIC scorpion_image opencv_calib3d
                      PRIVATE scorpion_warnings)
