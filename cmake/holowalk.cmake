# Shared build helpers: warnings, sanitizers and one call per library folder.

function(holowalk_target_defaults target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
    -Wno-sign-conversion)
  if(HOLOWALK_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(HOLOWALK_SANITIZE)
    target_compile_options(${target} PUBLIC -fsanitize=address,undefined -fno-omit-frame-pointer)
    target_link_options(${target} PUBLIC -fsanitize=address,undefined)
  endif()
endfunction()

# holowalk_library(NAME DEPS dep...): every .cpp in the calling folder becomes library
# holowalk_NAME (alias holowalk::NAME). Includes are rooted at the repository.
function(holowalk_library name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
  if(NOT sources)
    # A folder whose library has no code yet: a header-only interface.
    add_library(holowalk_${name} INTERFACE)
    target_include_directories(holowalk_${name} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(holowalk_${name} INTERFACE ${ARG_DEPS})
    add_library(holowalk::${name} ALIAS holowalk_${name})
    return()
  endif()
  add_library(holowalk_${name} STATIC ${sources})
  target_include_directories(holowalk_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(holowalk_${name} PUBLIC ${ARG_DEPS})
  holowalk_target_defaults(holowalk_${name})
  add_library(holowalk::${name} ALIAS holowalk_${name})
endfunction()

# holowalk_test(FOLDER DEPS dep...): every .cpp in tests/FOLDER becomes one Catch2 executable
# FOLDER_tests, each TEST_CASE registered with CTest.
function(holowalk_test folder)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${folder}_tests ${sources})
  target_link_libraries(${folder}_tests PRIVATE holowalk_catch_main ${ARG_DEPS})
  holowalk_target_defaults(${folder}_tests)
  target_compile_definitions(${folder}_tests PRIVATE
    HOLOWALK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HOLOWALK_BINARY="$<TARGET_FILE:holowalk>")
  add_dependencies(${folder}_tests holowalk)
  catch_discover_tests(${folder}_tests TEST_PREFIX "${folder}: "
    PROPERTIES ENVIRONMENT "HOLOWALK_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()
