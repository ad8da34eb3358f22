scorpion_add_unit_test(sensors CompensationTest.cpp DriverTest.cpp)
