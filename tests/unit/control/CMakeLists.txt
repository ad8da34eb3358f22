scorpion_add_unit_test(control StickShaperTest.cpp InputMappingTest.cpp PidTest.cpp
                       ControlLoopTest.cpp StationKeeperTest.cpp StationKeepingLoopTest.cpp)
