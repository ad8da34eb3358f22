add_library(scorpion_server STATIC
  BeastCompilation.cpp
  App.cpp
  CommandLine.cpp
  HttpSession.cpp
  ParameterTable.cpp
  PilotHandover.cpp
  PilotLease.cpp
  PilotRequests.cpp
  RestApi.cpp
  Server.cpp
  ServerConfig.cpp
  StaticFiles.cpp
  ThrusterLayoutJson.cpp
  TokenBucket.cpp
  mavlink/AsioLink.cpp
  mavlink/UdpLink.cpp
  mavlink/StreamLink.cpp
  mavlink/LinkFactory.cpp
  ThrusterPanel.cpp
  VehicleGateway.cpp
  WsHub.cpp
  WsSession.cpp
  perception/PerceptionConfig.cpp
  perception/PerceptionRoutes.cpp
  manipulator/ManipulatorService.cpp
  perception/PerceptionService.cpp
  video/CameraCalibration.cpp
  video/CameraFeed.cpp
  video/CameraJson.cpp
  video/MeasureRequest.cpp
  video/MeasurementJson.cpp
  video/MjpegSession.cpp
  video/VideoService.cpp
  recording/ByteRange.cpp
  recording/DetectionCsv.cpp
  recording/DetectionLog.cpp
  recording/RowFileWriter.cpp
  recording/DownloadSession.cpp
  recording/RecordingService.cpp
  webrtc/WebRtcMessages.cpp
  webrtc/WebRtcService.cpp
  auth/AccountStore.cpp
  auth/AuthConfig.cpp
  auth/AuthService.cpp
  auth/Authorizer.cpp
  auth/PasswordHasher.cpp
  auth/Role.cpp
  auth/SessionTokens.cpp
  alerts/AlertBook.cpp
  alerts/AlertsConfig.cpp
  faults/FaultService.cpp
  missionlog/EventCsv.cpp
  missionlog/MissionLogService.cpp
  missionlog/TelemetryCsv.cpp
  photosphere/AttitudeHistory.cpp
  photosphere/PhotosphereService.cpp
  photosphere/PhotosphereStore.cpp
  photosphere/StitchWorker.cpp
  photosphere/SweepTracker.cpp
  janus/HttpUrl.cpp
  janus/JanusApi.cpp
  janus/JanusConfig.cpp
  janus/JanusHttpTransport.cpp
  janus/JanusMountpoints.cpp
  janus/JanusService.cpp
  janus/RetryBackoff.cpp)
target_include_directories(scorpion_server PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(scorpion_server PUBLIC BOOST_ASIO_SEPARATE_COMPILATION
                           BOOST_BEAST_SEPARATE_COMPILATION BOOST_ASIO_NO_DEPRECATED)
# The web root's absolute path only on the one file that uses it, so that every other file of
# the server compiles to the same ccache key in any checkout (worktrees, clean clones).
set_source_files_properties(Server.cpp PROPERTIES COMPILE_DEFINITIONS
                            SCORPION_WEB_ROOT="${PROJECT_SOURCE_DIR}/web")
target_link_libraries(scorpion_server PUBLIC scorpion_proto scorpion_media scorpion_perception scorpion_vehicle Boost::headers
                      PRIVATE scorpion_warnings)

# Accounts: Argon2id password hashes and random tokens from Debian's libsodium.
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium>=1.0.18)
target_link_libraries(scorpion_server PUBLIC PkgConfig::SODIUM)

# Track ids and per-class counts on every camera's detections (PerceptionService).
target_link_libraries(scorpion_server PUBLIC scorpion_perception_tracking)
target_link_libraries(scorpion_server PUBLIC scorpion_calibration scorpion_measure)
# The photosphere's stitcher, run on the StitchWorker's thread.
target_link_libraries(scorpion_server PUBLIC scorpion_photosphere)

add_executable(scorpiond main.cpp)
target_link_libraries(scorpiond PRIVATE scorpion_server scorpion_warnings)

# The offline tool (scenarios, sweeps, plots) is its own library so that scorpiond links none of
# it nor the scenario runner; the unit tests of the CLI link it the same way.
add_library(scorpion_cli STATIC tools/ScorpionCli.cpp tools/DetectCommand.cpp)
target_link_libraries(scorpion_cli PUBLIC scorpion_server scorpion_scenario PRIVATE scorpion_warnings)
# The evaluation tools: labelled sets from the renderer, detectors scored on them.
target_sources(scorpion_cli PRIVATE tools/CliArgs.cpp tools/DatasetTruthSource.cpp
               tools/EvalCommand.cpp tools/SynthCommand.cpp tools/MavlinkCommand.cpp
               tools/UserCommand.cpp
               tools/SensorsCommand.cpp tools/CalibrateCommand.cpp tools/MeasureCommand.cpp
               tools/StitchCommand.cpp)
target_link_libraries(scorpion_cli PUBLIC scorpion_sim_dataset scorpion_perception_eval
                      scorpion_calibration scorpion_measure scorpion_photosphere)

add_executable(scorpion tools/scorpion_main.cpp)
target_link_libraries(scorpion PRIVATE scorpion_cli scorpion_warnings)
