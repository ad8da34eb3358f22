# scorpion_sim_camera: the simulator's cameras as sources: the renderer fed from the true pose
# at the camera's rate, and the default scene scorpiond renders.
add_library(scorpion_sim_camera STATIC SyntheticFeed.cpp GroundTruthLog.cpp BuiltInRenderer.cpp
            DeferredSyntheticView.cpp ScenePreparation.cpp SeabedOdometer.cpp)
target_link_libraries(scorpion_sim_camera PUBLIC scorpion_sim_render scorpion_visual_nav PkgConfig::GST
                      PRIVATE scorpion_warnings)
