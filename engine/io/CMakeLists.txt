file(GLOB EYESIM_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(eyesim_io STATIC ${EYESIM_IO_SOURCES})
target_link_libraries(eyesim_io PUBLIC eyesim_core PkgConfig::OIIO PRIVATE eyesim_warnings)
