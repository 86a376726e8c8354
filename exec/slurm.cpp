#include "exec/slurm.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/hash.h"
#include "core/text.h"

namespace exec {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

constexpr const char* kResultFormat = "holowalk-slurm-result/1";
constexpr const char* kManifestFormat = "holowalk-slurm-manifest/1";
constexpr std::size_t kStderrTailBytes = 4096;
constexpr std::size_t kMaxArrayTasks = 1000;

double SecondsSince(Clock::time_point from) {
  return std::chrono::duration<double>(Clock::now() - from).count();
}

std::string SignalName(int signal_number) {
  const char* abbrev = sigabbrev_np(signal_number);
  return abbrev ? fmt::format("SIG{}", abbrev) : fmt::format("signal {}", signal_number);
}

std::string ReadWhole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void WriteAtomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.parent_path() / ("." + path.filename().string() + ".tmp");
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw core::RuntimeError("cannot write `{}`", tmp.string());
    out << text;
    out.flush();
    if (!out) throw core::RuntimeError("cannot write `{}`", tmp.string());
  }
  fs::rename(tmp, path);
}

std::string ShellQuote(const std::string& text) {
  std::string out = "'";
  for (const char c : text) {
    if (c == '\'') out += "'\\''";
    else out += c;
  }
  return out + "'";
}

bool IsBlank(std::string_view text) {
  return std::all_of(text.begin(), text.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)); });
}

std::string Trim(std::string text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
  std::size_t start = 0;
  while (start < text.size() && std::isspace(static_cast<unsigned char>(text[start]))) ++start;
  return text.substr(start);
}

std::string Tail(const std::string& text, std::size_t bytes) {
  return text.size() <= bytes ? text : text.substr(text.size() - bytes);
}

std::string ResultFileName(const std::string& key, const std::string& job_id) {
  return key + "." + job_id + ".json";
}

// "JobState=TIMEOUT ExitCode=0:15" for a task, from scontrol (empty if unknown).
std::string TaskState(const std::string& job_id) {
  const ProgramOutput o = RunProgram({"scontrol", "-o", "show", "job", job_id});
  if (o.status != 0) return {};
  std::vector<std::string> parts;
  std::istringstream words(o.out);
  std::string word;
  while (words >> word) {
    if (word.starts_with("JobState=") || word.starts_with("ExitCode=") ||
        (word.starts_with("Reason=") && word != "Reason=None"))
      parts.push_back(word);
  }
  return core::Join(parts, " ");
}

// Task ids still pending or running among the array jobs (squeue -r lists each task).
std::optional<std::set<std::string>> AliveTasks(const std::set<std::string>& array_jobs) {
  std::set<std::string> alive;
  if (array_jobs.empty()) return alive;
  std::vector<std::string> ids(array_jobs.begin(), array_jobs.end());
  const ProgramOutput o = RunProgram({"squeue", "-h", "-r", "-j", core::Join(ids, ","), "-o", "%i|%T"});
  if (o.status != 0) {
    // Every job already purged from the controller: squeue refuses the list.
    if (o.err.find("Invalid job id") != std::string::npos) return alive;
    return std::nullopt;  // the controller did not answer: decide nothing this round
  }
  std::istringstream lines(o.out);
  std::string line;
  while (std::getline(lines, line)) {
    const auto bar = line.find('|');
    if (bar == std::string::npos) continue;
    alive.insert(Trim(line.substr(0, bar)));
  }
  return alive;
}

struct Counts {
  int pending = 0;
  int running = 0;
};

Counts QueueCounts(const std::set<std::string>& array_jobs) {
  Counts c;
  if (array_jobs.empty()) return c;
  std::vector<std::string> ids(array_jobs.begin(), array_jobs.end());
  const ProgramOutput o = RunProgram({"squeue", "-h", "-r", "-j", core::Join(ids, ","), "-o", "%T"});
  std::istringstream lines(o.out);
  std::string line;
  while (std::getline(lines, line)) {
    line = Trim(line);
    if (line == "PENDING") ++c.pending;
    else if (!line.empty()) ++c.running;
  }
  return c;
}

json ResultToJson(const SlurmResult& r) {
  return json{{"format", kResultFormat},     {"key", r.key},
              {"tag", r.tag},                {"attempt", r.attempt},
              {"job_id", r.job_id},          {"job_hash", r.job_hash},
              {"exit_code", r.exit_code},    {"signal", r.term_signal},
              {"timed_out", r.timed_out},    {"launch_error", r.launch_error},
              {"wall_s", r.wall_s},          {"host", ""},
              {"record", r.record},          {"stderr_tail", r.stderr_tail}};
}

}  // namespace

ProgramOutput RunProgram(const std::vector<std::string>& argv) {
  ProgramOutput result;
  if (argv.empty()) return result;
  int out_pipe[2];
  if (pipe2(out_pipe, O_CLOEXEC) != 0) return result;
  FILE* err_file = std::tmpfile();
  if (!err_file) {
    close(out_pipe[0]);
    close(out_pipe[1]);
    return result;
  }
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(out_pipe[1], 1);
    dup2(fileno(err_file), 2);
    const int null_fd = open("/dev/null", O_RDONLY);
    if (null_fd >= 0) dup2(null_fd, 0);
    execvp(args[0], args.data());
    const std::string message = fmt::format("cannot run {}: {}\n", argv[0], std::strerror(errno));
    [[maybe_unused]] const auto n = write(2, message.data(), message.size());
    _exit(127);
  }
  close(out_pipe[1]);
  if (pid < 0) {
    close(out_pipe[0]);
    std::fclose(err_file);
    return result;
  }
  char buffer[4096];
  for (;;) {
    const ssize_t n = read(out_pipe[0], buffer, sizeof buffer);
    if (n > 0) result.out.append(buffer, static_cast<std::size_t>(n));
    else if (n == 0 || errno != EINTR) break;
  }
  close(out_pipe[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  std::rewind(err_file);
  for (;;) {
    const std::size_t n = std::fread(buffer, 1, sizeof buffer, err_file);
    if (n == 0) break;
    result.err.append(buffer, n);
  }
  std::fclose(err_file);
  return result;
}

bool CancelSlurmJobs(const std::vector<std::string>& job_ids) {
  if (job_ids.empty()) return true;
  std::vector<std::string> argv = {"scancel"};
  argv.insert(argv.end(), job_ids.begin(), job_ids.end());
  return RunProgram(argv).status == 0;
}

std::string SlurmJobHash(const WorkerJob& job) {
  core::Hasher h;
  for (const auto& a : job.argv) {
    h.Add(a);
    h.Add(std::string_view("\0", 1));
  }
  h.Add("\n");
  h.Add(job.stdin_text);
  return h.hex();
}

SlurmResult ReadSlurmResult(const std::string& path) {
  json j;
  try {
    j = json::parse(ReadWhole(path));
  } catch (const json::exception& e) {
    throw core::RuntimeError("`{}` is not a Slurm result file (not JSON: {})", path, e.what());
  }
  if (!j.is_object() || j.value("format", "") != kResultFormat)
    throw core::RuntimeError("`{}` is not a Slurm result file (format is not \"{}\")", path, kResultFormat);
  SlurmResult r;
  try {
    r.path = path;
    r.key = j.at("key").get<std::string>();
    r.tag = j.at("tag").get<std::uint64_t>();
    r.attempt = j.at("attempt").get<int>();
    r.job_id = j.at("job_id").get<std::string>();
    r.job_hash = j.at("job_hash").get<std::string>();
    r.exit_code = j.at("exit_code").get<int>();
    r.term_signal = j.at("signal").get<int>();
    r.timed_out = j.at("timed_out").get<bool>();
    r.launch_error = j.at("launch_error").get<std::string>();
    r.wall_s = j.at("wall_s").get<double>();
    r.record = j.at("record").get<std::string>();
    r.stderr_tail = j.at("stderr_tail").get<std::string>();
  } catch (const json::exception& e) {
    throw core::RuntimeError("`{}`: a field of the Slurm result is missing or mistyped: {}", path, e.what());
  }
  return r;
}

std::vector<SlurmResult> ReadSlurmResults(const std::string& dir, const std::string& key_prefix,
                                          std::vector<std::string>* bad) {
  std::vector<SlurmResult> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  std::vector<fs::path> paths;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_regular_file() || name.starts_with(".") || !name.ends_with(".json") ||
        !name.starts_with(key_prefix))
      continue;
    paths.push_back(entry.path());
  }
  std::sort(paths.begin(), paths.end());
  for (const auto& p : paths) {
    try {
      out.push_back(ReadSlurmResult(p.string()));
    } catch (const core::Error& e) {
      if (bad) bad->push_back(e.what());
    }
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// The array task's side.

int RunSlurmTask(const std::string& manifest_path, int index) {
  if (index < 0) {
    const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
    if (!id) throw core::UsageError("slurm-task: no task index given and SLURM_ARRAY_TASK_ID is not set");
    index = std::atoi(id);
  }
  json manifest;
  try {
    manifest = json::parse(ReadWhole(manifest_path));
  } catch (const json::exception& e) {
    throw core::RuntimeError("slurm-task: manifest `{}` is not JSON: {}", manifest_path, e.what());
  }
  if (manifest.value("format", "") != kManifestFormat)
    throw core::RuntimeError("slurm-task: `{}` is not a manifest of format \"{}\"", manifest_path, kManifestFormat);
  const json& tasks = manifest.at("tasks");
  if (index >= static_cast<int>(tasks.size()))
    throw core::UsageError("slurm-task: task {} of `{}`, which has {} tasks", index, manifest_path, tasks.size());
  const json& task = tasks.at(static_cast<std::size_t>(index));
  const fs::path dir = manifest.at("results_dir").get<std::string>();
  const std::vector<std::string> argv = task.at("argv").get<std::vector<std::string>>();
  const std::string stdin_text = task.at("stdin").get<std::string>();
  const double deadline_s = task.at("deadline_s").get<double>();

  SlurmResult r;
  r.key = task.at("key").get<std::string>();
  r.tag = task.at("tag").get<std::uint64_t>();
  r.attempt = task.at("attempt").get<int>();
  r.job_hash = task.at("job_hash").get<std::string>();
  const char* array_job = std::getenv("SLURM_ARRAY_JOB_ID");
  r.job_id = fmt::format("{}_{}", array_job ? array_job : "local", index);

  const std::string stem = fmt::format(".{}.{}", r.key, r.job_id);
  const fs::path in_path = dir / (stem + ".stdin");
  const fs::path out_path = dir / (stem + ".stdout");
  const fs::path err_path = dir / (stem + ".stderr");
  {
    std::ofstream in(in_path, std::ios::binary | std::ios::trunc);
    in << stdin_text;
  }
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const auto start = Clock::now();
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    prctl(PR_SET_PDEATHSIG, SIGKILL);  // the worker dies with this task
    if (getppid() != parent) _exit(127);
    const int in_fd = open(in_path.c_str(), O_RDONLY);
    const int out_fd = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err_fd = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in_fd < 0 || out_fd < 0 || err_fd < 0) _exit(126);
    dup2(in_fd, 0);
    dup2(out_fd, 1);
    dup2(err_fd, 2);
    execvp(args[0], args.data());
    const std::string message = fmt::format("cannot start {}: {}\n", argv[0], std::strerror(errno));
    [[maybe_unused]] const auto n = write(2, message.data(), message.size());
    _exit(127);
  }
  if (pid < 0) {
    r.launch_error = fmt::format("fork failed: {}", std::strerror(errno));
  } else {
    setpgid(pid, pid);
    int status = 0;
    for (;;) {
      const pid_t done = waitpid(pid, &status, WNOHANG);
      if (done == pid) break;
      if (done < 0 && errno != EINTR) break;
      if (deadline_s > 0 && SecondsSince(start) > deadline_s) {
        r.timed_out = true;
        kill(-pid, SIGKILL);
        kill(pid, SIGKILL);
        while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
        }
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    kill(-pid, SIGKILL);  // whatever the worker left behind in its group
    if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) r.term_signal = WTERMSIG(status);
    if (r.exit_code == 127 || r.exit_code == 126) {
      const std::string err = ReadWhole(err_path.string());
      if (err.starts_with("cannot start")) r.launch_error = Trim(err);
    }
  }
  r.wall_s = SecondsSince(start);
  r.record = ReadWhole(out_path.string());
  r.stderr_tail = Tail(ReadWhole(err_path.string()), kStderrTailBytes);
  std::error_code ec;
  fs::remove(in_path, ec);
  fs::remove(out_path, ec);
  fs::remove(err_path, ec);
  WriteAtomically(dir / ResultFileName(r.key, r.job_id), ResultToJson(r).dump());
  return 0;
}

// ---------------------------------------------------------------------------------------------
// The submitting side.

SlurmPool::SlurmPool(SlurmPoolConfig config) : config_(std::move(config)) {
  if (config_.results_dir.empty()) throw core::UsageError("the Slurm back-end needs a results directory");
  if (config_.task_runner.empty()) throw core::UsageError("the Slurm back-end needs a task runner executable");
  config_.max_attempts = std::max(1, config_.max_attempts);
  if (config_.slurm.max_running < 0)
    throw core::UsageError("--max-running {} is not accepted; 0 (no limit) or more", config_.slurm.max_running);
}

namespace {

struct InFlight {
  std::size_t index = 0;
  int attempt = 1;
  std::string job_id;
  std::string path;
  std::optional<Clock::time_point> missing_since;  ///< first seen gone from squeue without file
};

class SlurmRun {
 public:
  SlurmRun(const SlurmPoolConfig& config, const std::vector<WorkerJob>& jobs,
           const SlurmPool::ResultCallback& on_result)
      : config_(config), jobs_(jobs), on_result_(on_result), on_submitted_(config.on_submitted),
        attempts_(jobs.size(), 0), failures_(jobs.size()) {
    for (std::size_t i = 0; i < jobs_.size(); ++i) {
      by_tag_[jobs_[i].tag] = i;
      hashes_.push_back(SlurmJobHash(jobs_[i]));
    }
  }

  PoolSummary Run(const std::vector<SlurmTask>& known) {
    fs::create_directories(config_.results_dir);
    fs::create_directories(fs::path(config_.results_dir) / "submit");
    fs::create_directories(fs::path(config_.results_dir) / "logs");
    try {
      std::vector<SlurmTask> all_known = known;
      if (config_.ledger) {
        for (const auto& t : ReadLedger()) all_known.push_back(t);
      }
      Adopt(all_known);
      Loop();
    } catch (...) {
      CancelInFlight();
      throw;
    }
    return summary_;
  }

 private:
  bool Stopped() const { return config_.stop && config_.stop->load(); }

  fs::path LedgerPath() const { return fs::path(config_.results_dir) / "submitted.jsonl"; }

  std::vector<SlurmTask> ReadLedger() const {
    std::vector<SlurmTask> out;
    std::ifstream in(LedgerPath());
    std::string line;
    while (std::getline(in, line)) {
      try {
        const json j = json::parse(line);
        if (j.at("key_prefix").get<std::string>() != config_.key_prefix) continue;
        out.push_back(SlurmTask{j.at("tag").get<std::uint64_t>(), j.at("attempt").get<int>(),
                                j.at("job_id").get<std::string>()});
      } catch (const json::exception&) {
        // a line cut short by a crash: ignore it
      }
    }
    return out;
  }

  void AppendLedger(const std::vector<SlurmTask>& tasks) const {
    std::ofstream out(LedgerPath(), std::ios::app);
    for (const auto& t : tasks)
      out << json{{"key_prefix", config_.key_prefix}, {"tag", t.tag}, {"attempt", t.attempt},
                  {"job_id", t.job_id}}.dump()
          << "\n";
    out.flush();
  }

  std::string Key(std::size_t index) const {
    return config_.key_prefix + std::to_string(jobs_[index].tag);
  }

  // Results already on disk (a finished attempt of this very job) and tasks still in the queue.
  void Adopt(const std::vector<SlurmTask>& known) {
    std::vector<bool> settled(jobs_.size(), false);
    std::map<std::string, const SlurmResult*> by_file;
    const std::vector<SlurmResult> results = ReadSlurmResults(config_.results_dir, config_.key_prefix);
    for (const auto& r : results) {
      const auto it = by_tag_.find(r.tag);
      if (it == by_tag_.end() || r.key != Key(it->second) || r.job_hash != hashes_[it->second]) continue;
      by_file[fs::path(r.path).filename().string()] = &r;
      attempts_[it->second] = std::max(attempts_[it->second], r.attempt);
    }
    // A finished attempt (ok or physics) settles the job; failed ones are history.
    for (const auto& r : results) {
      const auto it = by_tag_.find(r.tag);
      if (it == by_tag_.end() || settled[it->second] || r.key != Key(it->second) ||
          r.job_hash != hashes_[it->second])
        continue;
      if (Outcome(it->second, r).final_ok) {
        settled[it->second] = true;
        attempts_[it->second] = r.attempt;
        Handle(it->second, r.attempt, r);
      }
    }
    // Of a job's known tasks only the latest attempt can still matter.
    std::map<std::uint64_t, int> latest;
    for (const auto& k : known) latest[k.tag] = std::max(latest[k.tag], k.attempt);
    for (const auto& k : known) {
      const auto it = by_tag_.find(k.tag);
      if (it == by_tag_.end() || settled[it->second] || k.attempt != latest[k.tag]) continue;
      const std::size_t i = it->second;
      const std::string path = (fs::path(config_.results_dir) / ResultFileName(Key(i), k.job_id)).string();
      if (by_file.count(fs::path(path).filename().string())) continue;  // a failed attempt, done
      if (k.attempt < attempts_[i]) continue;
      attempts_[i] = k.attempt;
      settled[i] = true;
      in_flight_.push_back(InFlight{i, k.attempt, k.job_id, path, std::nullopt});
      array_jobs_.insert(k.job_id.substr(0, k.job_id.find('_')));
    }
    for (std::size_t i = 0; i < jobs_.size(); ++i) {
      if (settled[i]) continue;
      to_submit_.push_back(i);
    }
  }

  void Loop() {
    auto last_status = Clock::now();
    while (!to_submit_.empty() || !in_flight_.empty()) {
      if (Stopped()) {
        summary_.stopped = true;
        summary_.not_started += static_cast<int>(to_submit_.size());
        to_submit_.clear();
        CancelInFlight();
        for (auto& f : in_flight_) {
          JobResult r = Base(f.index);
          r.status = JobStatus::kCancelled;
          r.attempts = f.attempt;
          ++summary_.cancelled;
          on_result_(r);
        }
        in_flight_.clear();
        return;
      }
      while (!to_submit_.empty()) Submit();
      CheckFiles();
      if (!in_flight_.empty()) CheckQueue();
      if (config_.status && SecondsSince(last_status) >= config_.status_interval_s) {
        last_status = Clock::now();
        std::set<std::string> active;
        for (const auto& f : in_flight_) active.insert(f.job_id.substr(0, f.job_id.find('_')));
        const Counts c = QueueCounts(active);
        config_.status(fmt::format("slurm: {} running, {} pending, {} in flight (jobs {})", c.running,
                                   c.pending, in_flight_.size(),
                                   core::Join(std::vector<std::string>(active.begin(), active.end()), ",")));
      }
      if (!in_flight_.empty() || !to_submit_.empty())
        std::this_thread::sleep_for(std::chrono::duration<double>(config_.poll_interval_s));
    }
  }

  double DeadlineOf(std::size_t index) const {
    return jobs_[index].deadline_s > 0 ? jobs_[index].deadline_s : config_.default_deadline_s;
  }

  std::string TimeLimit(const std::vector<std::size_t>& batch) const {
    if (!config_.slurm.time_limit.empty()) return config_.slurm.time_limit;
    double longest = 0;
    for (const std::size_t i : batch) longest = std::max(longest, DeadlineOf(i));
    if (!std::isfinite(longest) || longest >= 1e9) return {};
    return std::to_string(static_cast<long long>(std::ceil(longest / 60.0)) + 1);
  }

  void Submit() {
    // Slurm's default MaxArraySize is 1001: larger lists go as several arrays.
    const std::size_t take = std::min(to_submit_.size(), kMaxArrayTasks);
    std::vector<std::size_t> batch(to_submit_.begin(), to_submit_.begin() + static_cast<std::ptrdiff_t>(take));
    to_submit_.erase(to_submit_.begin(), to_submit_.begin() + static_cast<std::ptrdiff_t>(take));
    const fs::path submit_dir = fs::path(config_.results_dir) / "submit";
    const std::string stem = fmt::format("{}-{}-{}-{}", config_.job_name, ::getpid(),
                                         std::chrono::system_clock::now().time_since_epoch().count(),
                                         submissions_++);
    json tasks = json::array();
    for (const std::size_t i : batch) {
      const int attempt = ++attempts_[i];
      tasks.push_back(json{{"key", Key(i)},
                           {"tag", jobs_[i].tag},
                           {"attempt", attempt},
                           {"job_hash", hashes_[i]},
                           {"argv", jobs_[i].argv},
                           {"stdin", jobs_[i].stdin_text},
                           {"deadline_s", std::isfinite(DeadlineOf(i)) ? DeadlineOf(i) : 0.0}});
    }
    const json manifest = {{"format", kManifestFormat},
                           {"results_dir", fs::absolute(config_.results_dir).string()},
                           {"tasks", tasks}};
    const fs::path manifest_path = fs::absolute(submit_dir / (stem + ".json"));
    WriteAtomically(manifest_path, manifest.dump());
    const fs::path script_path = fs::absolute(submit_dir / (stem + ".sh"));
    WriteAtomically(script_path, fmt::format("#!/bin/sh\n# holowalk array job: one task per job of {}\n"
                                             "exec {} slurm-task {}\n",
                                             manifest_path.filename().string(),
                                             ShellQuote(config_.task_runner),
                                             ShellQuote(manifest_path.string())));
    std::vector<std::string> argv = {"sbatch", "--parsable", "--job-name", config_.job_name};
    std::string array = fmt::format("--array=0-{}", batch.size() - 1);
    if (config_.slurm.max_running > 0) array += fmt::format("%{}", config_.slurm.max_running);
    argv.push_back(array);
    argv.push_back("--output=" + (fs::absolute(config_.results_dir) / "logs" / "%A_%a.out").string());
    argv.push_back("--chdir=" + fs::current_path().string());
    if (!config_.slurm.partition.empty()) argv.push_back("--partition=" + config_.slurm.partition);
    if (const std::string t = TimeLimit(batch); !t.empty()) argv.push_back("--time=" + t);
    argv.insert(argv.end(), config_.slurm.sbatch_args.begin(), config_.slurm.sbatch_args.end());
    argv.push_back(script_path.string());
    const ProgramOutput o = RunProgram(argv);
    if (o.status != 0) {
      throw core::RuntimeError("sbatch failed (exit status {}): {}; the command was: {}", o.status,
                         Trim(o.err + o.out), core::Join(argv, " "));
    }
    std::string array_job = Trim(o.out);
    if (const auto semi = array_job.find(';'); semi != std::string::npos) array_job.resize(semi);
    if (array_job.empty() || !std::all_of(array_job.begin(), array_job.end(), ::isdigit))
      throw core::RuntimeError("sbatch printed `{}`, not a job id; the command was: {}", Trim(o.out), core::Join(argv, " "));
    array_jobs_.insert(array_job);
    std::vector<SlurmTask> submitted;
    for (std::size_t k = 0; k < batch.size(); ++k) {
      const std::size_t i = batch[k];
      const std::string job_id = fmt::format("{}_{}", array_job, k);
      submitted.push_back(SlurmTask{jobs_[i].tag, attempts_[i], job_id});
      in_flight_.push_back(InFlight{i, attempts_[i], job_id,
                                    (fs::path(config_.results_dir) / ResultFileName(Key(i), job_id)).string(),
                                    std::nullopt});
    }
    if (config_.ledger) AppendLedger(submitted);
    if (on_submitted_) on_submitted_(submitted);
  }

  void CheckFiles() {
    for (std::size_t k = 0; k < in_flight_.size();) {
      std::error_code ec;
      if (fs::exists(in_flight_[k].path, ec)) {
        const InFlight f = in_flight_[k];
        in_flight_.erase(in_flight_.begin() + static_cast<std::ptrdiff_t>(k));
        SlurmResult r;
        try {
          r = ReadSlurmResult(f.path);
        } catch (const core::Error& e) {
          Fail(f.index, f.attempt, JobResult{}, fmt::format("unreadable result file: {}", e.what()));
          continue;
        }
        Handle(f.index, f.attempt, r);
      } else {
        ++k;
      }
    }
  }

  void CheckQueue() {
    std::set<std::string> arrays;
    for (const auto& f : in_flight_) arrays.insert(f.job_id.substr(0, f.job_id.find('_')));
    const auto alive = AliveTasks(arrays);
    if (!alive) return;
    for (std::size_t k = 0; k < in_flight_.size();) {
      InFlight& f = in_flight_[k];
      // Pending array tasks may show as "123_[4-9%2]" until they are split off: treat a
      // bracketed entry of the same array as covering every task of it.
      const std::string array = f.job_id.substr(0, f.job_id.find('_'));
      bool listed = alive->count(f.job_id) > 0;
      if (!listed) {
        for (const auto& a : *alive)
          if (a.starts_with(array + "_[")) listed = true;
      }
      if (listed) {
        f.missing_since.reset();
        ++k;
        continue;
      }
      std::error_code ec;
      if (fs::exists(f.path, ec)) {
        ++k;  // the next CheckFiles takes it
        continue;
      }
      if (!f.missing_since) f.missing_since = Clock::now();
      if (SecondsSince(*f.missing_since) < config_.lost_grace_s) {
        ++k;
        continue;
      }
      const InFlight gone = f;
      in_flight_.erase(in_flight_.begin() + static_cast<std::ptrdiff_t>(k));
      const std::string state = TaskState(gone.job_id);
      Fail(gone.index, gone.attempt, JobResult{},
           fmt::format("Slurm task {} ended without a result file{}", gone.job_id,
                       state.empty() ? std::string() : " (" + state + ")"));
    }
  }

  JobResult Base(std::size_t index) const {
    JobResult r;
    r.index = index;
    r.tag = jobs_[index].tag;
    return r;
  }

  struct Classified {
    bool final_ok = false;       ///< ok or physics: deliver
    JobStatus status = JobStatus::kFailed;
    std::string failure;         ///< infrastructure failure: retry
    bool retry = false;
  };

  // The local pool's rules (exec/worker_pool.h), applied to a result file.
  Classified Outcome(std::size_t index, const SlurmResult& r) const {
    Classified c;
    if (!r.launch_error.empty()) {
      c.retry = true;
      c.failure = "could not start the worker: " + r.launch_error;
    } else if (r.timed_out) {
      c.retry = true;
      c.failure = fmt::format("timed out after {:.3g} s (deadline {:.3g} s)", r.wall_s, DeadlineOf(index));
    } else if (r.term_signal != 0) {
      c.retry = true;
      c.failure = fmt::format("killed by {}", SignalName(r.term_signal));
    } else if (r.exit_code == config_.physics_exit_code) {
      c.final_ok = true;
      c.status = JobStatus::kPhysicsFailure;
    } else if (r.exit_code == 0) {
      if (IsBlank(r.record)) {
        c.retry = true;
        c.failure = "exited 0 without a record";
      } else if (config_.record_problem) {
        const std::string problem = config_.record_problem(jobs_[index], r.record);
        if (!problem.empty()) {
          c.retry = true;
          c.failure = "unusable record: " + problem;
        } else {
          c.final_ok = true;
          c.status = JobStatus::kOk;
        }
      } else {
        c.final_ok = true;
        c.status = JobStatus::kOk;
      }
    } else {
      const auto& infra = config_.infrastructure_exit_codes;
      if (std::find(infra.begin(), infra.end(), r.exit_code) != infra.end()) {
        c.retry = true;
        c.failure = fmt::format("exit status {}", r.exit_code);
      } else {
        c.failure = fmt::format("exit status {} (not an infrastructure status: not retried)", r.exit_code);
      }
    }
    return c;
  }

  void Handle(std::size_t index, int attempt, const SlurmResult& file) {
    JobResult r = Base(index);
    r.exit_code = file.exit_code;
    r.term_signal = file.term_signal;
    r.timed_out = file.timed_out;
    r.record = file.record;
    r.stderr_tail = file.stderr_tail;
    r.wall_s = file.wall_s;
    const Classified c = Outcome(index, file);
    if (c.final_ok) {
      r.status = c.status;
      r.attempts = attempt;
      r.failures = failures_[index];
      if (c.status == JobStatus::kOk) ++summary_.ok;
      else ++summary_.physics;
      on_result_(r);
      return;
    }
    if (!c.retry) {
      failures_[index].push_back(c.failure);
      r.status = JobStatus::kFailed;
      r.attempts = attempt;
      r.failures = failures_[index];
      ++summary_.failed;
      on_result_(r);
      return;
    }
    Fail(index, attempt, r, c.failure);
  }

  // An infrastructure failure of one attempt: resubmit, or report the job as failed.
  void Fail(std::size_t index, int attempt, JobResult last, const std::string& failure) {
    failures_[index].push_back(fmt::format("attempt {}: {}", attempt, failure));
    if (attempt < config_.max_attempts && !Stopped()) {
      to_submit_.push_back(index);
      return;
    }
    JobResult r = std::move(last);
    r.index = index;
    r.tag = jobs_[index].tag;
    r.status = JobStatus::kFailed;
    r.attempts = attempt;
    r.failures = failures_[index];
    ++summary_.failed;
    on_result_(r);
  }

  void CancelInFlight() {
    std::vector<std::string> ids;
    for (const auto& f : in_flight_) ids.push_back(f.job_id);
    CancelSlurmJobs(ids);
  }

  const SlurmPoolConfig& config_;
  const std::vector<WorkerJob>& jobs_;
  const SlurmPool::ResultCallback& on_result_;
  const std::function<void(const std::vector<SlurmTask>&)>& on_submitted_;
  std::map<std::uint64_t, std::size_t> by_tag_;
  std::vector<std::string> hashes_;
  std::vector<int> attempts_;
  std::vector<std::vector<std::string>> failures_;
  std::vector<std::size_t> to_submit_;
  std::vector<InFlight> in_flight_;
  std::set<std::string> array_jobs_;
  PoolSummary summary_;
  int submissions_ = 0;
};

}  // namespace

PoolSummary SlurmPool::Run(const std::vector<WorkerJob>& jobs, const ResultCallback& on_result) {
  return SlurmRun(config_, jobs, on_result).Run(config_.known);
}

}  // namespace exec
