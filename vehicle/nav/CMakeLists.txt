target_sources(scorpion_vehicle PRIVATE NavEstimator.cpp)
