scorpion_add_unit_test(sim HydroParamsTest.cpp RigidBodySimTest.cpp ThrusterModelTest.cpp
                       SensorModelTest.cpp SimConfigTest.cpp CurrentModelTest.cpp FaultSetTest.cpp)
