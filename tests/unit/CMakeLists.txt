
set(SCORPION_UNIT_LIBS scorpion_server scorpion_scenario scorpion_media scorpion_vehicle scorpion_proto)
# The folders mirror the source tree: tests/unit/vehicle/<area>, tests/unit/server, tests/unit/proto.
foreach(area core allocation sim sim/render sim/camera sim/dataset nav control safety backend mavlink sensors manipulator manipulator/hw scenario
        image calibration measure photosphere perception perception/markers perception/cracks media
        media/capture media/webrtc media/record)
  add_subdirectory(vehicle/${area})
endforeach()
add_subdirectory(proto)
add_subdirectory(server)
add_subdirectory(server/tools)
add_subdirectory(server/perception)
add_subdirectory(server/webrtc)
add_subdirectory(server/janus)
add_subdirectory(server/recording)
add_subdirectory(server/video)
add_subdirectory(server/auth)
add_subdirectory(server/photosphere)
add_subdirectory(server/missionlog)
