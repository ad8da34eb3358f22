scorpion_add_unit_test(measure CaliperTest.cpp ClickRefinerTest.cpp MeasureRenderTest.cpp
                       WedgeCornerFitterTest.cpp FrameMeasurerTest.cpp SizeRangerTest.cpp
                       DetectionRangerTest.cpp)
target_link_libraries(unit_measure PRIVATE scorpion_measure scorpion_sim_render)
