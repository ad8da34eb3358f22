# The zero-heap tests' counting operator new, linked into the programs that check it.
add_library(scorpion_heap_counter OBJECT support/HeapCounter.cpp)
target_include_directories(scorpion_heap_counter PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(scorpion_heap_counter PRIVATE scorpion_warnings)

set(SCORPION_UNIT_LIBS scorpion_server scorpion_scenario scorpion_vision scorpion_vehicle scorpion_proto)
foreach(area core allocation sim nav control safety backend proto server vision video stream scenario)
  add_subdirectory(${area})
endforeach()
