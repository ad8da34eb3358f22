target_sources(scorpion_vehicle PRIVATE HydroParams.cpp RigidBodySim.cpp ThrusterModel.cpp
                                        SensorModel.cpp SensorProfiles.cpp CurrentModel.cpp
                                        SimConfig.cpp)
