# End-to-end tests: the real scorpiond on a free port, driven over REST and WebSocket by
# node:test clients (ws, ajv from tests/package.json). They run in every build, sanitizers
# included, since the server is what they exercise.
find_program(NODE_EXECUTABLE node REQUIRED)
set(SCORPION_NODE_MODULES ${PROJECT_SOURCE_DIR}/tests/node_modules)
if(NOT EXISTS ${SCORPION_NODE_MODULES}/ws)
  message(WARNING "tests/node_modules is missing: run package-scripts/setup.sh (npm ci in tests/)")
endif()

foreach(name rest ws_pilot ws_errors ws_failsafe lifecycle video thrusters parameters recording shutdown limits
             detections detection_log ardusub manipulators faults measure photosphere missionlog
             distance)
  add_test(NAME integration.${name}
           COMMAND ${NODE_EXECUTABLE} --test --test-reporter=spec
                   ${CMAKE_CURRENT_SOURCE_DIR}/${name}.test.mjs)
  set_tests_properties(integration.${name} PROPERTIES
    LABELS integration TIMEOUT 180
    ENVIRONMENT "SCORPIOND=$<TARGET_FILE:scorpiond>;${SCORPION_TEST_ENV}")
endforeach()
# The video test encodes noise JPEGs for several clients: enough load to starve a browser
# test's timing on a 2-core machine, so it never runs beside one.
set_tests_properties(integration.video PROPERTIES RESOURCE_LOCK chromium)
# The perception test's tiny YOLO models (written when the unit tests are built).
foreach(name perception perception_ws)
  add_test(NAME integration.${name}
           COMMAND ${NODE_EXECUTABLE} --test --test-reporter=spec
                   ${CMAKE_CURRENT_SOURCE_DIR}/${name}.test.mjs)
  set_tests_properties(integration.${name} PROPERTIES LABELS integration TIMEOUT 180
    ENVIRONMENT "SCORPIOND=$<TARGET_FILE:scorpiond>;SCORPION_YOLO_MODELS=${SCORPION_YOLO_MODELS};${SCORPION_TEST_ENV}")
endforeach()
# Our MAVLink codec against node-mavlink (the scorpion CLI speaks the frames).
add_test(NAME integration.mavlink_codec
         COMMAND ${NODE_EXECUTABLE} --test --test-reporter=spec
                 ${CMAKE_CURRENT_SOURCE_DIR}/mavlink_codec.test.mjs)
set_tests_properties(integration.mavlink_codec PROPERTIES LABELS integration TIMEOUT 180
  ENVIRONMENT "SCORPION_CLI=$<TARGET_FILE:scorpion>;${SCORPION_TEST_ENV}")
# Accounts and logins (auth on): the scorpion CLI creates the accounts.
add_test(NAME integration.auth
         COMMAND ${NODE_EXECUTABLE} --test --test-reporter=spec ${CMAKE_CURRENT_SOURCE_DIR}/auth.test.mjs)
set_tests_properties(integration.auth PROPERTIES LABELS integration TIMEOUT 180
  ENVIRONMENT "SCORPIOND=$<TARGET_FILE:scorpiond>;SCORPION_CLI=$<TARGET_FILE:scorpion>;${SCORPION_TEST_ENV}")
# The pilot's hand-over (auth off and on).
add_test(NAME integration.pilot_handover
         COMMAND ${NODE_EXECUTABLE} --test --test-reporter=spec ${CMAKE_CURRENT_SOURCE_DIR}/pilot_handover.test.mjs)
set_tests_properties(integration.pilot_handover PROPERTIES LABELS integration TIMEOUT 180
  ENVIRONMENT "SCORPIOND=$<TARGET_FILE:scorpiond>;SCORPION_CLI=$<TARGET_FILE:scorpion>;${SCORPION_TEST_ENV}")
# docs/scripting.md's dive, run as written with curl and jq (auth on).
add_test(NAME integration.scripting
         COMMAND ${NODE_EXECUTABLE} --test --test-reporter=spec ${CMAKE_CURRENT_SOURCE_DIR}/scripting.test.mjs)
set_tests_properties(integration.scripting PROPERTIES LABELS integration TIMEOUT 180
  ENVIRONMENT "SCORPIOND=$<TARGET_FILE:scorpiond>;SCORPION_CLI=$<TARGET_FILE:scorpion>;${SCORPION_TEST_ENV}")
