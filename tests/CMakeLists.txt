add_library(holowalk_catch_main STATIC catch_main.cpp)
target_link_libraries(holowalk_catch_main PUBLIC Catch2::Catch2)
target_compile_features(holowalk_catch_main PUBLIC cxx_std_20)
add_custom_target(holowalk_tests)

holowalk_test(core DEPS holowalk::core)
holowalk_test(exec DEPS holowalk::exec)
holowalk_test(agent DEPS holowalk::agent)
holowalk_test(simspark DEPS holowalk::simspark)
holowalk_test(referee DEPS holowalk::referee)
# The scenario tests write their courses as text, through the course file loader.
holowalk_test(protocols DEPS holowalk::protocols holowalk::params)
holowalk_test(serve DEPS holowalk::serve holowalk::params)
holowalk_test(params DEPS holowalk::params)
holowalk_test(league DEPS holowalk::league)
holowalk_test(reports DEPS holowalk::reports holowalk::params)
holowalk_test(app DEPS holowalk::reports holowalk::simspark)

# Test support programs (not Catch2 tests). fake_worker is a scripted worker process for the
# worker-pool tests, which find it through HOLOWALK_FAKE_WORKER.
if(TARGET exec_worker_pool_test)
  add_executable(holowalk_fake_worker support/fake_worker.cpp)
  holowalk_target_defaults(holowalk_fake_worker)
  add_dependencies(exec_worker_pool_test holowalk_fake_worker)
  target_compile_definitions(exec_worker_pool_test PRIVATE
    HOLOWALK_FAKE_WORKER="$<TARGET_FILE:holowalk_fake_worker>")
endif()

# holowalk_fake_game stands in for `holowalk game` in the league tests (scripted scores,
# crashes, hangs, aborted games); they find it through HOLOWALK_FAKE_GAME.
if(NOT DEFINED HOLOWALK_TEST_FOLDERS OR "league" IN_LIST HOLOWALK_TEST_FOLDERS)
  add_executable(holowalk_fake_game support/fake_game.cpp)
  target_link_libraries(holowalk_fake_game PRIVATE holowalk::core)
  holowalk_target_defaults(holowalk_fake_game)
  file(GLOB league_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/league/*_test.cpp)
  foreach(source ${league_test_sources})
    get_filename_component(stem ${source} NAME_WE)
    add_dependencies(league_${stem} holowalk_fake_game)
    target_compile_definitions(league_${stem} PRIVATE
      HOLOWALK_FAKE_GAME="$<TARGET_FILE:holowalk_fake_game>")
  endforeach()
endif()

# The real-server test runs `holowalk speed --server` (simspark tests do not otherwise need the
# executable) and scripts/simspark-local.
if(TARGET simspark_real_server_test)
  add_dependencies(simspark_real_server_test holowalk)
  target_link_libraries(simspark_real_server_test PRIVATE nlohmann_json::nlohmann_json)
endif()

# The libFuzzer target of the SimSpark protocol readers (tests/simspark/fuzz/protocol_fuzz.cpp
# says how to run it); only with -DHOLOWALK_FUZZ=ON and clang.
if(HOLOWALK_FUZZ)
  add_executable(simspark_protocol_fuzz simspark/fuzz/protocol_fuzz.cpp)
  target_link_libraries(simspark_protocol_fuzz PRIVATE holowalk::simspark)
  target_link_options(simspark_protocol_fuzz PRIVATE -fsanitize=fuzzer)
  holowalk_target_defaults(simspark_protocol_fuzz)
endif()
