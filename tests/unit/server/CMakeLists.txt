scorpion_add_unit_test(server PilotLeaseTest.cpp PilotRequestsTest.cpp TokenBucketTest.cpp ServerConfigTest.cpp RoutesTest.cpp ScorpionCliTest.cpp
                       ParameterTableTest.cpp WsSessionTest.cpp AlertBookTest.cpp)
target_link_libraries(unit_server PRIVATE scorpion_cli)
