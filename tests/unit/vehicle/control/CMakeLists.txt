scorpion_add_unit_test(control StickShaperTest.cpp InputMappingTest.cpp PidTest.cpp
                       ControlLoopTest.cpp IncrementalThrustTest.cpp BumplessTransferTest.cpp
                       ThrustModesTest.cpp StationKeeperTest.cpp StationKeepingLoopTest.cpp
                       WeathervaneTest.cpp LoopTimingTest.cpp EffortOutputTest.cpp
                       FaultResponseTest.cpp YawSweepTest.cpp YawSweepLoopTest.cpp)
# Its own program: it replaces the global operator new to count allocations.
add_executable(unit_control_noheap ControlLoopNoHeapTest.cpp)
target_link_libraries(unit_control_noheap PRIVATE GTest::gtest_main scorpion_warnings scorpion_vehicle
                                          scorpion_heap_counter)
gtest_discover_tests(unit_control_noheap TEST_PREFIX "unit.control." DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS unit)
