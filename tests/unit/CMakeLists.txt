set(SCORPION_UNIT_LIBS scorpion_server scorpion_scenario scorpion_vision scorpion_vehicle scorpion_proto)
foreach(area core allocation sim nav control safety backend proto server vision video stream scenario)
  add_subdirectory(${area})
endforeach()
