target_sources(scorpion_vehicle PRIVATE SteadyClock.cpp Euler.cpp)
