# Shared build helpers: warnings, sanitizers and one call per library folder.

function(holowalk_target_defaults target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
    -Wno-sign-conversion)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    # GCC 12 reports false -Wrestrict positives inside std::string at -O3 (GCC bug 105329).
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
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

# holowalk_test(FOLDER DEPS dep...): every tests/FOLDER/NAME_test.cpp becomes one Catch2
# executable FOLDER_NAME_test, each TEST_CASE registered with CTest as "FOLDER_NAME_test: case".
# Tags starting with "." (e.g. [.slow]) hide a case from CTest; run it by hand.
# Test folders whose tests never run the holowalk executable (they build without waiting for it).
set(HOLOWALK_TESTS_WITHOUT_BINARY core exec agent simspark)
# Tests of those folders that do run the executable; a build of chosen test folders (the
# sanitizer build of scripts/test) leaves them out rather than build the whole executable.
set(HOLOWALK_TESTS_NEEDING_BINARY simspark_real_server_test)

function(holowalk_test folder)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  if(DEFINED HOLOWALK_TEST_FOLDERS AND NOT folder IN_LIST HOLOWALK_TEST_FOLDERS)
    return()
  endif()
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  foreach(source ${sources})
    get_filename_component(stem ${source} NAME_WE)
    # CTest splits test names at ';', so a test case name must not contain one.
    file(STRINGS ${source} bad_names REGEX "TEST_CASE\\(\"[^\"]*;")
    if(bad_names)
      message(FATAL_ERROR "${source}: a TEST_CASE name contains ';', which CTest splits into two "
        "tests; use ',' instead: ${bad_names}")
    endif()
    set(target ${folder}_${stem})
    if(DEFINED HOLOWALK_TEST_FOLDERS AND target IN_LIST HOLOWALK_TESTS_NEEDING_BINARY)
      continue()
    endif()
    add_executable(${target} ${source})
    target_link_libraries(${target} PRIVATE holowalk_catch_main ${ARG_DEPS})
    holowalk_target_defaults(${target})
    target_compile_definitions(${target} PRIVATE
      HOLOWALK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      HOLOWALK_BINARY="$<TARGET_FILE:holowalk>")
    if(NOT folder IN_LIST HOLOWALK_TESTS_WITHOUT_BINARY)
      add_dependencies(${target} holowalk)
    endif()
    add_dependencies(holowalk_tests ${target})
    catch_discover_tests(${target} TEST_PREFIX "${target}: "
      PROPERTIES ENVIRONMENT "HOLOWALK_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
endfunction()
