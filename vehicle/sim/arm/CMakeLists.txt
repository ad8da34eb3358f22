# The simulated manipulators: DC motor, gearbox and lead-screw models behind the axis controllers.
target_sources(scorpion_vehicle PRIVATE MotorAxisModel.cpp SimArm.cpp)
