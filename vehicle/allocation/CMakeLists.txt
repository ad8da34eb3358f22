# The T200 tables are compiled in: the generator re-runs whenever a CSV or the script changes.
# The rule lives in this directory, so a custom target carries it to scorpion_vehicle (defined
# one level up, where a plain generated source would have no rule).
file(GLOB t200_csv CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/data/t200/T200_*V.csv")
set(t200_generated "${CMAKE_CURRENT_BINARY_DIR}/T200EmbeddedData.cpp")
add_custom_command(
  OUTPUT "${t200_generated}"
  COMMAND "${CMAKE_COMMAND}" "-DINPUT_DIR=${CMAKE_CURRENT_SOURCE_DIR}/data/t200"
          "-DOUTPUT=${t200_generated}" -P "${CMAKE_CURRENT_SOURCE_DIR}/EmbedT200Tables.cmake"
  DEPENDS ${t200_csv} "${CMAKE_CURRENT_SOURCE_DIR}/EmbedT200Tables.cmake"
  COMMENT "Embedding the T200 performance tables"
  VERBATIM)
add_custom_target(scorpion_t200_tables DEPENDS "${t200_generated}")
add_dependencies(scorpion_vehicle scorpion_t200_tables)

target_sources(
  scorpion_vehicle
  PRIVATE ThrusterLayout.cpp
          EffectivenessMatrix.cpp
          T200Table.cpp
          "${t200_generated}"
          PwmMapper.cpp
          AllocationLimits.cpp
          Allocator.cpp
          BoxQpSolver.cpp
          BvlsAllocator.cpp
          HorizontalCapacity.cpp
          PseudoInverseAllocator.cpp
          GroupScalingAllocator.cpp
          AllocationSetup.cpp)
