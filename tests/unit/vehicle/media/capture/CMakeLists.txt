scorpion_add_unit_test(media.capture CameraConfigTest.cpp CameraPipelineTest.cpp I420PainterTest.cpp
                       FrameWatchdogTest.cpp FreezeDetectorTest.cpp FrameRingTest.cpp)
