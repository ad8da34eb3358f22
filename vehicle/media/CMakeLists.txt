# scorpion_media: GStreamer only: camera capture, the branches off it (frames, MJPEG, H.264),
# WebRTC peers and recording. libnice is linked directly because ICE addresses are set by hand.
pkg_check_modules(NICE REQUIRED IMPORTED_TARGET nice>=0.1.18)
add_library(scorpion_media STATIC
  AppSinkSample.cpp
  CameraSet.cpp
  CameraStream.cpp
  ElementReaper.cpp
  FrameBranch.cpp
  FrameStamp.cpp
  GstChain.cpp
  GstElements.cpp
  H264Encoder.cpp
  KeyframeLimiter.cpp
  MjpegBranch.cpp
  RtcpFeedback.cpp
  RtcpLink.cpp
  RtpPush.cpp
  TeeBranch.cpp
  capture/CameraConfig.cpp
  capture/CameraHints.cpp
  capture/CameraKind.cpp
  capture/CameraPipeline.cpp
  capture/FrameIndex.cpp
  capture/FrameSignature.cpp
  capture/FrameWatchdog.cpp
  capture/FrameRing.cpp
  capture/FreezeDetector.cpp
  capture/I420Painter.cpp
  capture/LatestFrame.cpp
  capture/MappedI420.cpp
  capture/PipelineDescription.cpp
  capture/SampleImage.cpp
  record/Recorder.cpp
  record/RecordingStore.cpp
  record/SyncedFileWriter.cpp
  webrtc/IceAddresses.cpp
  webrtc/IceAgent.cpp
  webrtc/WebRtcFanout.cpp
  webrtc/WebRtcPeer.cpp)
target_include_directories(scorpion_media PUBLIC ${PROJECT_SOURCE_DIR})
# webrtcbin's library is marked unstable upstream; 1.22 is the version this code is written for.
target_compile_definitions(scorpion_media PUBLIC GST_USE_UNSTABLE_API)
target_link_libraries(scorpion_media PUBLIC scorpion_sim_camera scorpion_image
                      PkgConfig::GST PkgConfig::NICE PRIVATE scorpion_warnings)
