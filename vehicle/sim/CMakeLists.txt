target_sources(scorpion_vehicle PRIVATE HydroParams.cpp RigidBodySim.cpp ThrusterModel.cpp
                                        SensorModel.cpp SensorProfiles.cpp CurrentModel.cpp
                                        SimConfig.cpp)
target_sources(scorpion_vehicle PRIVATE faults/FaultKind.cpp faults/FaultSet.cpp
                                        faults/FaultEffects.cpp)
