# Accounts, passwords, sessions and the role table (server/auth), and `scorpion user`.
scorpion_add_unit_test(server.auth AuthorizerTest.cpp AccountStoreTest.cpp PasswordHasherTest.cpp
                       SessionTokensTest.cpp AuthConfigTest.cpp UserCommandTest.cpp)
target_link_libraries(unit_server_auth PRIVATE scorpion_cli)
