cmake_minimum_required(VERSION 3.25)
project(holowalk VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(HOLOWALK_BUILD_TESTS "Build the Catch2 test suite" ON)
option(HOLOWALK_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(HOLOWALK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HOLOWALK_FUZZ "Build the libFuzzer target of the SimSpark protocol readers (clang)" OFF)
if(HOLOWALK_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HOLOWALK_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  # Coverage for libFuzzer in every library; the fuzz target links the fuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SQLite3 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(fmt REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(ZLIB REQUIRED)

include(cmake/holowalk.cmake)

# The git revision baked into the executable (holowalk --version) is read at build time, not
# here: see the holowalk_version target in app/CMakeLists.txt and cmake/version.cmake.
find_package(Git QUIET)

# Dependencies point one way: core <- agent <- referee <- protocols <- params <- league <-
# reports <- app, a folder using only those before it; exec (worker processes and Slurm, on core)
# is used by the folders that need it: params and league run workers, app serves them; simspark
# (the real simulator's protocols) uses agent and core only; serve (holowalk's world as a
# SimSpark server) composes simspark and referee.
add_subdirectory(core)
add_subdirectory(exec)
add_subdirectory(agent)
add_subdirectory(simspark)
add_subdirectory(referee)
add_subdirectory(protocols)
add_subdirectory(serve)
add_subdirectory(params)
add_subdirectory(league)
add_subdirectory(reports)
add_subdirectory(app)

if(HOLOWALK_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(CTest)
  include(Catch)
  add_subdirectory(tests)
endif()
