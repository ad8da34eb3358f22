# scorpion_measure: the underwater caliper, pure (undistorted clicks refined to sub-pixel, the
# scale from a reference of known length, lengths with their expected error), and ranges to
# objects of known size (SizeRanger; DetectionRanger puts them on detections).
add_library(scorpion_measure STATIC Caliper.cpp ClickRefiner.cpp WedgeCornerFitter.cpp
                                     FrameMeasurer.cpp SizeRanger.cpp DetectionRanger.cpp)
target_link_libraries(scorpion_measure PUBLIC scorpion_image PRIVATE scorpion_warnings)
