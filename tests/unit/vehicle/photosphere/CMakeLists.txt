scorpion_add_unit_test(photosphere BundleAdjusterTest.cpp EquirectProjectionTest.cpp
                       ExposureGainsTest.cpp RotationRansacTest.cpp PhotosphereSweepTest.cpp)
target_link_libraries(unit_photosphere PRIVATE scorpion_photosphere scorpion_sweep_frames)
