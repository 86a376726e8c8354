// The back-end choice (exec/backend.h): names, checks of the user's options, and the one
// conversion of the Slurm settings into the Slurm pool's configuration.

#include "exec/backend.h"

#include <catch2/catch.hpp>

#include "tests/support/usage_error.h"

using test_support::UsageErrorOf;

TEST_CASE("back-ends are named local and slurm, and nothing else is accepted") {
  CHECK(exec::ParseBackend("local") == exec::Backend::kLocal);
  CHECK(exec::ParseBackend("slurm") == exec::Backend::kSlurm);
  CHECK(exec::BackendName(exec::Backend::kSlurm) == "slurm");
  CHECK(exec::BackendName(exec::ParseBackend(exec::BackendName(exec::Backend::kLocal))) == "local");
  CHECK(UsageErrorOf([] { exec::ParseBackend("cloud"); }) ==
        "--backend cloud is not accepted; accepted: local, slurm");
  CHECK_THAT(UsageErrorOf([] { exec::ParseBackend("Slurm"); }), Catch::Contains("--backend Slurm"));
}

TEST_CASE("back-end options a cluster cannot run with are usage errors naming the flag") {
  exec::BackendOptions options;
  CHECK_NOTHROW(exec::CheckBackendOptions(options));
  options.slurm.max_running = -1;
  CHECK_THAT(UsageErrorOf([&] { exec::CheckBackendOptions(options); }),
             Catch::Contains("--max-running -1"));
  options.slurm.max_running = 0;
  options.poll_interval_s = 0;
  CHECK_THAT(UsageErrorOf([&] { exec::CheckBackendOptions(options); }),
             Catch::Contains("--slurm-poll-interval 0"));
  options.poll_interval_s = 0.2;
  options.backend = exec::Backend::kSlurm;
  CHECK_THAT(UsageErrorOf([&] { exec::CheckBackendOptions(options); }),
             Catch::Contains("needs the holowalk executable"));
  options.task_runner = "/usr/bin/holowalk";
  CHECK_NOTHROW(exec::CheckBackendOptions(options));
}

TEST_CASE("results go beside the store unless a directory is given") {
  exec::BackendOptions options;
  CHECK(exec::ResultsDir(options, "/data/run.db") == "/data/run.db.results");
  options.results_dir = "/shared/results";
  CHECK(exec::ResultsDir(options, "/data/run.db") == "/shared/results");
}

TEST_CASE("the Slurm pool gets the user's settings and the campaign's needs") {
  exec::BackendOptions options;
  options.backend = exec::Backend::kSlurm;
  options.slurm.partition = "debug";
  options.slurm.time_limit = "30";
  options.slurm.max_running = 4;
  options.slurm.sbatch_args = {"--qos=long"};
  options.task_runner = "/opt/holowalk";
  options.poll_interval_s = 0.5;
  options.lost_grace_s = 7.0;
  options.status_interval_s = 30.0;
  exec::RunnerConfig config;
  config.default_deadline_s = 120.0;
  config.max_attempts = 0;  // raised to one attempt
  config.job_name = "holowalk-league";
  config.key_prefix = "game-";
  config.results_dir = "/shared/r";
  config.ledger = true;
  config.known = {exec::SlurmTask{3, 2, "41_3"}};
  const exec::SlurmPoolConfig c = exec::SlurmPoolConfigFor(options, config);
  CHECK(c.slurm.partition == "debug");
  CHECK(c.slurm.time_limit == "30");
  CHECK(c.slurm.max_running == 4);
  CHECK(c.slurm.sbatch_args == std::vector<std::string>{"--qos=long"});
  CHECK(c.task_runner == "/opt/holowalk");
  CHECK(c.poll_interval_s == 0.5);
  CHECK(c.lost_grace_s == 7.0);
  CHECK(c.status_interval_s == 30.0);
  CHECK(c.default_deadline_s == 120.0);
  CHECK(c.max_attempts == 1);
  CHECK(c.job_name == "holowalk-league");
  CHECK(c.key_prefix == "game-");
  CHECK(c.results_dir == "/shared/r");
  CHECK(c.ledger);
  REQUIRE(c.known.size() == 1);
  CHECK(c.known[0].job_id == "41_3");
  const exec::WorkerPoolConfig local = exec::LocalPoolConfig(config);
  CHECK(local.default_deadline_s == 120.0);
  CHECK(local.max_attempts == 1);
}
