scorpion_add_unit_test(server.janus HttpUrlTest.cpp JanusApiTest.cpp JanusConfigTest.cpp JanusMountpointsTest.cpp RetryBackoffTest.cpp)
