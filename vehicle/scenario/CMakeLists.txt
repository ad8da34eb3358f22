# Scripted dives through the real control loop and simulator (JSON in, report/trace/plot out).
add_library(scorpion_scenario STATIC Scenario.cpp ScenarioReport.cpp ScenarioRunner.cpp
            TraceWriter.cpp SvgPlot.cpp StationKeepingSweep.cpp)
target_include_directories(scorpion_scenario PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(scorpion_scenario PUBLIC scorpion_vehicle scorpion_sim_camera nlohmann_json::nlohmann_json
                      PRIVATE scorpion_warnings)
