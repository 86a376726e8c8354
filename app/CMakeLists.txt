file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The version and git revision live in one generated file, so a new revision recompiles only it.
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)
add_executable(holowalk ${app_sources} ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
target_link_libraries(holowalk PRIVATE holowalk::reports CLI11::CLI11)
holowalk_target_defaults(holowalk)
