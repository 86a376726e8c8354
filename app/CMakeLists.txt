file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The version and git revision live in one generated file, written at *build* time by
# cmake/version.cmake (every build runs it; it rewrites version.cpp only when the revision or
# the template changed, so an unchanged revision recompiles and relinks nothing).
set(holowalk_version_cpp ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
add_custom_target(holowalk_version ALL
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DTEMPLATE=${CMAKE_CURRENT_SOURCE_DIR}/version.cpp.in
    -DOUTPUT=${holowalk_version_cpp}
    -DPROJECT_VERSION=${PROJECT_VERSION}
    -DGIT_EXECUTABLE=${GIT_EXECUTABLE}
    -P ${PROJECT_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${holowalk_version_cpp}
  COMMENT "Git revision for holowalk --version"
  VERBATIM)
add_executable(holowalk ${app_sources} ${holowalk_version_cpp})
add_dependencies(holowalk holowalk_version)
target_link_libraries(holowalk PRIVATE holowalk::reports holowalk::serve holowalk::simspark CLI11::CLI11)
holowalk_target_defaults(holowalk)
