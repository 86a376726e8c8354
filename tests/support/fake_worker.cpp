// A scripted stand-in for a worker process (`holowalk game`, `holowalk evaluate`), used by the
// worker-pool tests. The first argument picks the behaviour:
//   echo                     copy stdin to stdout byte for byte; a line on stderr
//   print TEXT               print TEXT (no newline added)
//   exit CODE [TEXT]         print TEXT, exit with CODE
//   interval SECONDS         print "START_NS END_NS" (CLOCK_MONOTONIC) around a sleep
//   sleep SECONDS            sleep, then print "slept"
//   crash                    die by SIGSEGV
//   crash-times N FILE       die by SIGSEGV on the first N runs (counted in FILE), then print
//   hang PIDFILE             fork a grandchild; write "LEADER GRANDCHILD" to PIDFILE; hang
//   leave PIDFILE            fork a grandchild that hangs; write PIDFILE; print and exit 0
//   stderr BYTES             write BYTES bytes to stderr, ending "END", then print "ok"

#include <signal.h>
#include <time.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>

namespace {

long long MonotonicNs() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<long long>(t.tv_sec) * 1000000000LL + t.tv_nsec;
}

void SleepSeconds(double seconds) {
  timespec t{};
  t.tv_sec = static_cast<time_t>(seconds);
  t.tv_nsec = static_cast<long>((seconds - static_cast<double>(t.tv_sec)) * 1e9);
  while (nanosleep(&t, &t) != 0) {
  }
}

[[noreturn]] void Hang() {
  for (;;) pause();
}

[[noreturn]] void Crash() {
  signal(SIGSEGV, SIG_DFL);
  raise(SIGSEGV);
  std::abort();
}

// Writes the file whole (write, then rename) so a reader never sees half of it.
void WriteFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    out << text;
  }
  std::rename(tmp.c_str(), path.c_str());
}

pid_t ForkHangingGrandchild() {
  const pid_t pid = fork();
  if (pid == 0) Hang();
  return pid;
}

int Usage() {
  std::cerr << "fake_worker: unknown or incomplete arguments\n";
  return 64;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return Usage();
  const std::string mode = argv[1];
  if (mode == "echo") {
    const std::string input((std::istreambuf_iterator<char>(std::cin)),
                            std::istreambuf_iterator<char>());
    std::cout << input << std::flush;
    std::cerr << "echoed " << input.size() << " bytes\n";
    return 0;
  }
  if (mode == "print" && argc >= 3) {
    std::cout << argv[2];
    return 0;
  }
  if (mode == "exit" && argc >= 3) {
    if (argc >= 4) std::cout << argv[3];
    return std::atoi(argv[2]);
  }
  if (mode == "interval" && argc >= 3) {
    const long long start = MonotonicNs();
    SleepSeconds(std::atof(argv[2]));
    std::cout << start << ' ' << MonotonicNs() << '\n';
    return 0;
  }
  if (mode == "sleep" && argc >= 3) {
    SleepSeconds(std::atof(argv[2]));
    std::cout << "slept\n";
    return 0;
  }
  if (mode == "crash") Crash();
  if (mode == "crash-times" && argc >= 4) {
    int runs = 0;
    std::ifstream(argv[3]) >> runs;
    WriteFileAtomically(argv[3], std::to_string(runs + 1));
    if (runs < std::atoi(argv[2])) Crash();
    std::cout << "ok after " << runs << " crashes\n";
    return 0;
  }
  if ((mode == "hang" || mode == "leave") && argc >= 3) {
    const pid_t grandchild = ForkHangingGrandchild();
    WriteFileAtomically(argv[2], std::to_string(getpid()) + " " + std::to_string(grandchild));
    if (mode == "hang") Hang();
    std::cout << "left a grandchild behind\n";
    return 0;
  }
  if (mode == "stderr" && argc >= 3) {
    const std::string text(static_cast<std::size_t>(std::atol(argv[2])), 'x');
    std::cerr << text << "END" << std::flush;
    std::cout << "ok\n";
    return 0;
  }
  return Usage();
}
