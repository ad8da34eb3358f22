# unit tests of safety: the health supervisor's rules, pure, on times passed in.
scorpion_add_unit_test(safety ThresholdLevelTest.cpp AlertSupervisorTest.cpp)
