# scorpion_sim_dataset: labelled sets from the simulator's renderer (seeded scene sampling,
# image degradations, YOLO labels and exact-truth sidecars) for training and evaluation.
add_library(scorpion_sim_dataset STATIC ChessboardViews.cpp DatasetKind.cpp DatasetReader.cpp DatasetWriter.cpp ImageDegrader.cpp
            SampleRenderer.cpp SceneSampler.cpp TruthProjector.cpp)
target_link_libraries(scorpion_sim_dataset PUBLIC scorpion_sim_render nlohmann_json::nlohmann_json
                      PRIVATE scorpion_warnings)
