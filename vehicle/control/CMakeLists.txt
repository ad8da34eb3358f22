target_sources(scorpion_vehicle PRIVATE StickShaper.cpp InputMapping.cpp Pid.cpp ControlMode.cpp ModeController.cpp StationKeeper.cpp Weathervane.cpp YawSweep.cpp LoopTiming.cpp
               IncrementalThrust.cpp BumplessTransfer.cpp ControlLoop.cpp ControlLoopConfig.cpp AllocationStage.cpp ActuatorOutput.cpp)
