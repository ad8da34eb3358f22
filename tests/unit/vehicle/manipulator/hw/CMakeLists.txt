scorpion_add_unit_test(manipulator.hw HardwareTest.cpp)
