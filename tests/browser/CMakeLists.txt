# Browser tests: node:test + playwright-core driving Debian's Chromium against the real scorpiond.
# They need node, /usr/bin/chromium and tests/node_modules (npm ci in tests/); when one is
# missing the test fails and says which, rather than quietly not running.
find_program(SCORPION_NODE node)
if(NOT SCORPION_NODE)
  message(WARNING "node not found: the console tests are not registered (apt-get install nodejs)")
  return()
endif()

# The console's DOM-free logic needs only node.
add_test(NAME browser.console_units
         COMMAND ${SCORPION_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/console-units.test.mjs)
set_tests_properties(browser.console_units PROPERTIES LABELS "browser;unit" TIMEOUT 60)
add_test(NAME browser.console_views_units
         COMMAND ${SCORPION_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/console-views-units.test.mjs)
set_tests_properties(browser.console_views_units PROPERTIES LABELS "browser;unit" TIMEOUT 60)
add_test(NAME browser.video_units
         COMMAND ${SCORPION_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/video-units.test.mjs)
set_tests_properties(browser.video_units PROPERTIES LABELS "browser;unit" TIMEOUT 60)
add_test(NAME browser.detection_list_units
         COMMAND ${SCORPION_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/detection-list-units.test.mjs)
set_tests_properties(browser.detection_list_units PROPERTIES LABELS "browser;unit" TIMEOUT 60)
add_test(NAME browser.alerts_units
         COMMAND ${SCORPION_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/alerts-units.test.mjs)
set_tests_properties(browser.alerts_units PROPERTIES LABELS "browser;unit" TIMEOUT 60)
add_test(NAME browser.cockpit_units
         COMMAND ${SCORPION_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/cockpit-units.test.mjs)
set_tests_properties(browser.cockpit_units PROPERTIES LABELS "browser;unit" TIMEOUT 60)
add_test(NAME browser.photosphere_units
         COMMAND ${SCORPION_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/photosphere-units.test.mjs)
set_tests_properties(browser.photosphere_units PROPERTIES LABELS "browser;unit" TIMEOUT 60)
add_test(NAME browser.caliper_units
         COMMAND ${SCORPION_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/caliper-units.test.mjs)
set_tests_properties(browser.caliper_units PROPERTIES LABELS "browser;unit" TIMEOUT 60)
add_test(NAME browser.webrtc_units
         COMMAND ${SCORPION_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/webrtc-units.test.mjs)
set_tests_properties(browser.webrtc_units PROPERTIES LABELS "browser;unit" TIMEOUT 60)

if(SCORPION_BROWSER_TESTS)
  add_test(NAME browser.console
           COMMAND ${SCORPION_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/console.test.mjs)
  set_tests_properties(browser.console PROPERTIES
    LABELS browser
    TIMEOUT 180
    RESOURCE_LOCK chromium
    ENVIRONMENT "SCORPIOND=$<TARGET_FILE:scorpiond>;SCORPION_ARTIFACTS=${CMAKE_BINARY_DIR}/artifacts")
  add_test(NAME browser.video COMMAND ${SCORPION_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/video.test.mjs)
  set_tests_properties(browser.video PROPERTIES LABELS browser TIMEOUT 180 RESOURCE_LOCK chromium
    ENVIRONMENT "SCORPIOND=$<TARGET_FILE:scorpiond>;SCORPION_ARTIFACTS=${CMAKE_BINARY_DIR}/artifacts")
  add_test(NAME browser.detections COMMAND ${SCORPION_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/detections.test.mjs)
  set_tests_properties(browser.detections PROPERTIES LABELS browser TIMEOUT 180 RESOURCE_LOCK chromium
    ENVIRONMENT "SCORPIOND=$<TARGET_FILE:scorpiond>;SCORPION_ARTIFACTS=${CMAKE_BINARY_DIR}/artifacts")
  add_test(NAME browser.cockpit COMMAND ${SCORPION_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/cockpit.test.mjs)
  set_tests_properties(browser.cockpit PROPERTIES LABELS browser TIMEOUT 200 RESOURCE_LOCK chromium
    ENVIRONMENT "SCORPIOND=$<TARGET_FILE:scorpiond>;SCORPION_ARTIFACTS=${CMAKE_BINARY_DIR}/artifacts")
  add_test(NAME browser.alerts COMMAND ${SCORPION_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/alerts.test.mjs)
  set_tests_properties(browser.alerts PROPERTIES LABELS browser TIMEOUT 200 RESOURCE_LOCK chromium
    ENVIRONMENT "SCORPIOND=$<TARGET_FILE:scorpiond>;SCORPION_ARTIFACTS=${CMAKE_BINARY_DIR}/artifacts")
  add_test(NAME browser.handover COMMAND ${SCORPION_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/handover.test.mjs)
  set_tests_properties(browser.handover PROPERTIES LABELS browser TIMEOUT 180 RESOURCE_LOCK chromium
    ENVIRONMENT "SCORPIOND=$<TARGET_FILE:scorpiond>;SCORPION_ARTIFACTS=${CMAKE_BINARY_DIR}/artifacts")
  add_test(NAME browser.photosphere COMMAND ${SCORPION_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/photosphere.test.mjs)
  set_tests_properties(browser.photosphere PROPERTIES LABELS browser TIMEOUT 200 RESOURCE_LOCK chromium
    ENVIRONMENT "SCORPIOND=$<TARGET_FILE:scorpiond>;SCORPION_ARTIFACTS=${CMAKE_BINARY_DIR}/artifacts")
  add_test(NAME browser.caliper COMMAND ${SCORPION_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/caliper.test.mjs)
  set_tests_properties(browser.caliper PROPERTIES LABELS browser TIMEOUT 270 RESOURCE_LOCK chromium
    ENVIRONMENT "SCORPIOND=$<TARGET_FILE:scorpiond>;SCORPION_ARTIFACTS=${CMAKE_BINARY_DIR}/artifacts")
  add_test(NAME browser.login COMMAND ${SCORPION_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/login.test.mjs)
  set_tests_properties(browser.login PROPERTIES LABELS browser TIMEOUT 180 RESOURCE_LOCK chromium
    ENVIRONMENT "SCORPIOND=$<TARGET_FILE:scorpiond>;SCORPION_ARTIFACTS=${CMAKE_BINARY_DIR}/artifacts")
  # WebRTC: in a loopback-only network namespace (unshare -n as root, -rn otherwise).
  add_test(NAME browser.webrtc
           COMMAND ${SCORPION_NODE} --test --test-reporter=spec ${CMAKE_CURRENT_SOURCE_DIR}/webrtc.test.mjs)
  set_tests_properties(browser.webrtc PROPERTIES
    LABELS browser
    TIMEOUT 200
    RESOURCE_LOCK chromium
    ENVIRONMENT "SCORPIOND=$<TARGET_FILE:scorpiond>")
  add_test(NAME browser.webrtc_console
           COMMAND ${SCORPION_NODE} --test --test-reporter=spec ${CMAKE_CURRENT_SOURCE_DIR}/webrtc-console.test.mjs)
  set_tests_properties(browser.webrtc_console PROPERTIES LABELS browser TIMEOUT 180
    RESOURCE_LOCK chromium ENVIRONMENT "SCORPIOND=$<TARGET_FILE:scorpiond>")
  # Through a real topside Janus on a veth pair in a network namespace the script makes (and
  # removes whatever happens); skipped, saying why, only where namespaces cannot be made.
  add_test(NAME browser.topside COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/topside-netns.sh)
  set_tests_properties(browser.topside PROPERTIES LABELS browser TIMEOUT 200 SKIP_RETURN_CODE 77
    RESOURCE_LOCK chromium
    ENVIRONMENT "SCORPIOND=$<TARGET_FILE:scorpiond>;SCORPION_ARTIFACTS=${CMAKE_BINARY_DIR}/artifacts")
endif()
