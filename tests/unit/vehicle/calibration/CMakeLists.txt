scorpion_add_unit_test(calibration BoardSpecTest.cpp ChessboardCalibratorTest.cpp
                       CalibrationFileTest.cpp)
target_link_libraries(unit_calibration PRIVATE scorpion_calibration scorpion_sim_dataset)
