add_library(scorpion_server STATIC BeastCompilation.cpp)
target_include_directories(scorpion_server PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(scorpion_server PUBLIC BOOST_ASIO_SEPARATE_COMPILATION
                           BOOST_BEAST_SEPARATE_COMPILATION BOOST_ASIO_NO_DEPRECATED)
target_link_libraries(scorpion_server PUBLIC scorpion_proto scorpion_vehicle Boost::headers
                      PRIVATE scorpion_warnings)
