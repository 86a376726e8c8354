#include "exec/progress.h"

#include <catch2/catch.hpp>
#include <sstream>
#include <string>

TEST_CASE("progress line shows counts, rate and ETA in the agreed format", "[progress]") {
  // 28 left at 30.1 games/h: 28 / 30.1 h = 3348.8 s = 55.8 min, printed rounded as 0h56m.
  exec::ProgressSnapshot s;
  s.done = 12;
  s.total = 40;
  s.rate_per_h = 30.1;
  s.eta_s = 28.0 / 30.1 * 3600.0;
  CHECK(exec::FormatProgress(s, "games") == "12/40 games  30.1 games/h  ETA 0h56m");
}

TEST_CASE("ETA formats as hours and zero-padded minutes", "[progress]") {
  CHECK(exec::FormatEta(0.0) == "0h00m");
  CHECK(exec::FormatEta(29.0) == "0h00m");
  CHECK(exec::FormatEta(31.0) == "0h01m");
  // 13 h 5 min = 47100 s.
  CHECK(exec::FormatEta(47100.0) == "13h05m");
  // 59.6 min rounds to 60 min, which carries into the hour.
  CHECK(exec::FormatEta(59.6 * 60.0) == "1h00m");
  CHECK(exec::FormatEta(std::nullopt) == "--");
}

TEST_CASE("rate and ETA follow the completions of the session", "[progress]") {
  exec::Progress progress(40, 0, 0.0);
  CHECK(progress.Snapshot(100.0).rate_per_h == 0.0);
  CHECK_FALSE(progress.Snapshot(100.0).eta_s.has_value());
  // One game every 120 s: 12 games by t = 1440 s, inside the 1800 s window, so the rate is
  // 12 / 1440 s * 3600 = 30 games/h and 28 left take 28 / 30 h = 56 min.
  for (int i = 1; i <= 12; ++i) progress.Add(120.0 * i);
  const exec::ProgressSnapshot s = progress.Snapshot(1440.0);
  CHECK(s.done == 12);
  CHECK(s.rate_per_h == Approx(30.0));
  REQUIRE(s.eta_s.has_value());
  CHECK(*s.eta_s == Approx(56.0 * 60.0));
  CHECK(exec::FormatProgress(s, "games") == "12/40 games  30.0 games/h  ETA 0h56m");
}

TEST_CASE("the moving rate forgets completions older than its window", "[progress]") {
  exec::Progress progress(40, 0, 0.0, exec::ProgressConfig{.unit = "games", .rate_window_s = 600});
  // Six slow games (every 200 s, 18/h) then six fast ones (every 100 s, 36/h).
  for (int i = 1; i <= 6; ++i) progress.Add(200.0 * i);
  for (int i = 1; i <= 6; ++i) progress.Add(1200.0 + 100.0 * i);
  // At t = 1850 the window [1250, 1850] holds the six fast games: 6 / 600 s * 3600 = 36/h,
  // while the session average would be 12 / 1850 s * 3600 = 23.4/h. 28 left: 28 / 36 h = 46.7
  // min, printed 0h47m.
  const exec::ProgressSnapshot s = progress.Snapshot(1850.0);
  CHECK(s.rate_per_h == Approx(36.0));
  CHECK(exec::FormatEta(s.eta_s) == "0h47m");
}

TEST_CASE("work done before a resume counts in the totals but not in the rate", "[progress]") {
  exec::Progress progress(40, 10, 0.0);
  progress.Add(600.0);
  progress.Add(1200.0);
  // 2 games in 1200 s = 6/h; 28 left take 28 / 6 h = 4 h 40 min.
  const exec::ProgressSnapshot s = progress.Snapshot(1200.0);
  CHECK(s.done == 12);
  CHECK(s.rate_per_h == Approx(6.0));
  CHECK(exec::FormatEta(s.eta_s) == "4h40m");
}

TEST_CASE("finished work has a zero ETA", "[progress]") {
  exec::Progress progress(2, 1, 0.0);
  progress.Add(10.0);
  CHECK(progress.Snapshot(10.0).eta_s == 0.0);
}

TEST_CASE("the printer throttles lines by its injected clock", "[progress]") {
  double now_s = 0.0;
  std::ostringstream out;
  exec::ProgressPrinter printer(
      out, exec::Progress(3, 0, 0.0), [&now_s] { return now_s; }, 10.0);
  now_s = 1.0;
  printer.Add();  // first line: printed
  now_s = 5.0;
  printer.Add();  // 4 s after the last line: not printed
  now_s = 6.0;
  printer.Add();  // all done: printed regardless
  const std::string text = out.str();
  // Line 1: 1 game in 1 s = 3600/h, 2 left take 2 s. Line 2: 3 games in 6 s = 1800/h.
  CHECK(text ==
        "1/3 games  3600.0 games/h  ETA 0h00m\n"
        "3/3 games  1800.0 games/h  ETA 0h00m\n");
}
