#The manipulators : axis control(ramps, soft limits, grip - and-hold), the dead - man, the layouts
#of Stinger and Pincer.Pure; the BTS7960 drivers are in manipulator / hw.
target_sources(scorpion_vehicle PRIVATE
                   ContinuousAngle.cpp AxisController.cpp Manipulator.cpp ManipulatorLayouts.cpp)
