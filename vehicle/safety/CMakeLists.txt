# sources of vehicle/safety: the input watchdog (header only) and the health supervisor.
target_sources(scorpion_vehicle PRIVATE SupervisorThresholds.cpp ThresholdLevel.cpp
                                        AlertSupervisor.cpp)
