file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(holowalk ${app_sources})
target_link_libraries(holowalk PRIVATE holowalk::reports CLI11::CLI11)
target_compile_definitions(holowalk PRIVATE
  HOLOWALK_VERSION="${PROJECT_VERSION}" HOLOWALK_GIT_REVISION="${HOLOWALK_GIT_REVISION}")
holowalk_target_defaults(holowalk)
