# `scorpion detect` on images (with the tiny YOLO models of tests/unit/vehicle/perception/dnn),
# `scorpion synth`, `scorpion eval`, `scorpion mavlink`, `scorpion calibrate` and `scorpion stitch`.
scorpion_add_unit_test(server.tools DetectCommandTest.cpp SynthCommandTest.cpp EvalCommandTest.cpp
                       MavlinkCommandTest.cpp SensorsCommandTest.cpp CalibrateCommandTest.cpp
                       MeasureCommandTest.cpp StitchCommandTest.cpp)
target_link_libraries(unit_server_tools PRIVATE scorpion_cli scorpion_sweep_frames)
add_dependencies(unit_server_tools yolo_test_models)
target_compile_definitions(unit_server_tools PRIVATE SCORPION_YOLO_MODELS="${SCORPION_YOLO_MODELS}")
