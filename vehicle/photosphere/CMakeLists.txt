# scorpion_photosphere: the 360-degree photosphere from a yaw sweep (ORB, FLANN LSH, rotation
# RANSAC, bundle adjustment, spherical warp, exposure gains, multi-band blending round the loop).
find_package(OpenCV 4.6 REQUIRED COMPONENTS features2d flann calib3d stitching)
add_library(scorpion_photosphere STATIC BundleAdjuster.cpp EquirectProjection.cpp
            ExposureGains.cpp FeatureFinder.cpp PairMatcher.cpp PhotosphereStitcher.cpp
            RotationRansac.cpp SphereBlender.cpp SphereWarper.cpp)
target_link_libraries(scorpion_photosphere PUBLIC scorpion_image opencv_features2d opencv_flann
                      opencv_calib3d opencv_stitching PRIVATE scorpion_warnings)
