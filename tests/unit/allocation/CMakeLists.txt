# unit tests of allocation: scorpion_add_unit_test(allocation <files>)
scorpion_add_unit_test(
  allocation
  T200TableTest.cpp
  PwmMapperTest.cpp
  AllocationLimitsTest.cpp
  BoxQpSolverTest.cpp
  BvlsAllocatorTest.cpp
  BaselineAllocatorTest.cpp
  AllocatorNoHeapTest.cpp
  HorizontalCapacityTest.cpp)
target_compile_definitions(unit_allocation
                           PRIVATE SCORPION_T200_DATA_DIR="${PROJECT_SOURCE_DIR}/vehicle/allocation/data/t200")

# An independent check of BvlsAllocator against scipy's lsq_linear(method='bvls'). Debian's
# python3-scipy cannot be installed beside libboost1.81-dev, so the set-up script unpacks it
# into this directory; the test is skipped (not passed) when the directory is missing.
set(SCORPION_SCIPY_DIR "/opt/scorpion-scipy/usr/lib/python3/dist-packages"
    CACHE PATH "Directory holding Debian's unpacked python3-scipy package")
add_executable(alloc_scipy_cases ScipyCaseEmitter.cpp)
target_link_libraries(alloc_scipy_cases PRIVATE scorpion_vehicle scorpion_warnings)
add_test(NAME unit.allocation.scipy_bvls
         COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/check_bvls_against_scipy.py"
                 --emitter "$<TARGET_FILE:alloc_scipy_cases>" --scipy-dir "${SCORPION_SCIPY_DIR}"
                 --work-dir "${CMAKE_CURRENT_BINARY_DIR}/scipy_bvls")
set_tests_properties(unit.allocation.scipy_bvls PROPERTIES
                     SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS unit
                     ENVIRONMENT "PYTHONPATH=${SCORPION_SCIPY_DIR}")

# The same independence for the horizontal force envelope: an exact LP in scipy (HiGHS).
add_executable(alloc_envelope_cases EnvelopeCaseEmitter.cpp)
target_link_libraries(alloc_envelope_cases PRIVATE scorpion_vehicle scorpion_warnings)
add_test(NAME unit.allocation.scipy_envelope
         COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/check_envelope_against_scipy.py"
                 --emitter "$<TARGET_FILE:alloc_envelope_cases>" --scipy-dir "${SCORPION_SCIPY_DIR}"
                 --work-dir "${CMAKE_CURRENT_BINARY_DIR}/scipy_envelope")
set_tests_properties(unit.allocation.scipy_envelope PROPERTIES
                     SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS unit
                     ENVIRONMENT "PYTHONPATH=${SCORPION_SCIPY_DIR}")
