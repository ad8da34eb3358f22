include(EmbedDocuments.cmake)
file(GLOB SCORPION_SCHEMAS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS schemas/*.json)
scorpion_embed_documents(${CMAKE_CURRENT_BINARY_DIR}/EmbeddedDocumentsData.cpp openapi.json
                         ${SCORPION_SCHEMAS})

add_library(scorpion_proto STATIC FieldReader.cpp ClientMessages.cpp FaultMessages.cpp ServerMessages.cpp
            DetectionsMessage.cpp EmbeddedDocuments.cpp
            ${CMAKE_CURRENT_BINARY_DIR}/EmbeddedDocumentsData.cpp)
target_include_directories(scorpion_proto PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(scorpion_proto PUBLIC nlohmann_json::nlohmann_json scorpion_vehicle
                      PRIVATE scorpion_warnings)
