file(GLOB EYESIM_EYE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(eyesim_eye STATIC ${EYESIM_EYE_SOURCES})
target_link_libraries(eyesim_eye PUBLIC eyesim_core nlohmann_json::nlohmann_json PRIVATE eyesim_warnings)
