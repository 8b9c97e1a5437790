// flight::Progress (flight/progress.hpp): the text of a progress line, the estimate of the
// time left, and what each mode writes when (a terminal, a log file, quiet), on a clock of the
// test's own.
#include "flight/progress.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <string>

namespace {

using flight::Progress;
using flight::ProgressMode;

// A scratch file that a Progress writes into, read back whole.
class Capture {
 public:
  Capture() {
    char name[] = "/tmp/progress_test_XXXXXX";
    fd_ = ::mkstemp(name);
    ::unlink(name);
  }
  ~Capture() { ::close(fd_); }
  int fd() const { return fd_; }
  std::string text() const {
    std::string all;
    char buffer[4096];
    ssize_t n = 0;
    for (off_t at = 0; (n = ::pread(fd_, buffer, sizeof buffer, at)) > 0; at += n) all.append(buffer, static_cast<std::size_t>(n));
    return all;
  }

 private:
  int fd_ = -1;
};

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

TEST(Progress, LineSaysHowFarTheTimeTakenAndTheTimeLeftAtTheRateSoFar) {
  const Progress p({"spin-up", "step", 1000}, {});
  // 250 steps in 50 s: 750 more at 5 steps/s take 150 s.
  EXPECT_EQ(p.line(250, 50.0, "lift 3900 N"),
            "[spin-up] step 250 of 1000   25 %  elapsed 50 s  left ~2 min 30 s  |  lift 3900 N");
  EXPECT_EQ(p.line(0, 3.0, ""), "[spin-up] step 0 of 1000    0 %  elapsed 3 s  left ?");
  EXPECT_EQ(p.line(1000, 200.4, "done"), "[spin-up] step 1000 of 1000  100 %  took 3 min 20 s  |  done");
}

TEST(Progress, TimeLeftCountsOnlyTheWorkDoneInThisRun) {
  // A flight resumed at step 500 of 1000 that flew 100 steps in 10 s: 400 more take 40 s.
  EXPECT_DOUBLE_EQ(*flight::time_left_s(10.0, 600, 1000, 500), 40.0);
  EXPECT_FALSE(flight::time_left_s(10.0, 500, 1000, 500).has_value());
  EXPECT_DOUBLE_EQ(*flight::time_left_s(10.0, 1000, 1000), 0.0);
  const Progress resumed({"flight", "step", 1000, 500}, {});
  EXPECT_EQ(resumed.line(600, 10.0, ""), "[flight] step 600 of 1000   60 %  elapsed 10 s  left ~40 s");
}

TEST(Progress, DurationsReadAsSecondsMinutesOrHours) {
  EXPECT_EQ(flight::format_duration(-3.0), "0 s");
  EXPECT_EQ(flight::format_duration(0.4), "0 s");
  EXPECT_EQ(flight::format_duration(59.4), "59 s");
  EXPECT_EQ(flight::format_duration(59.6), "1 min 00 s");
  EXPECT_EQ(flight::format_duration(3599.0), "59 min 59 s");
  EXPECT_EQ(flight::format_duration(3725.0), "1 h 02 min");
}

TEST(Progress, TerminalRewritesOneLineInPlaceAtMostTwiceASecondAndEndsItAtTheFinish) {
  Capture out;
  double now = 0.0;
  Progress p({"flight", "step", 80}, {{out.fd(), ProgressMode::terminal}}, [&] { return now; });
  for (int k = 0; k <= 8; ++k, now += 0.25) p.update(k, "t = " + std::to_string(k));  // 0 .. 2 s
  p.finish();
  const std::string text = out.text();
  // Drawn at 0, 0.5, 1, 1.5 and 2 s, then the finish: each a carriage return, the line and a
  // clear to its end; only the finish ends the line.
  EXPECT_EQ(count(text, "\r"), 6u) << text;
  EXPECT_EQ(count(text, "\033[K"), 6u) << text;
  EXPECT_EQ(count(text, "\n"), 1u) << text;
  EXPECT_EQ(text.back(), '\n');
  EXPECT_NE(text.find("\r[flight] step 4 of 80    5 %  elapsed 1 s  left ~19 s  |  t = 4\033[K"), std::string::npos) << text;
  EXPECT_EQ(text.find("t = 1\033"), std::string::npos) << "redrawn within half a second: " << text;
}

TEST(Progress, TerminalLineLeftOpenByAFailedTaskIsEndedWhenTheProgressGoes) {
  Capture out;
  double now = 0.0;
  {
    Progress p({"spin-up", "step", 100}, {{out.fd(), ProgressMode::terminal}}, [&] { return now; });
    p.update(3);
    EXPECT_EQ(count(out.text(), "\n"), 0u);
  }  // an exception would leave the same way
  EXPECT_TRUE(out.text().ends_with("\033[K\n")) << out.text();
  EXPECT_EQ(count(out.text(), "\n"), 1u);
}

TEST(Progress, LogGetsAPlainLineAtTheStartAndAtEveryTenthOfTheWorkAndNoRepeatAtTheFinish) {
  Capture out;
  double now = 0.0;
  Progress p({"spin-up", "step", 1000}, {{out.fd(), ProgressMode::lines}}, [&] { return now; });
  for (int k = 1; k <= 1000; ++k) {
    now += 0.01;
    p.update(k, "lift " + std::to_string(k / 100 * 100) + " N");
  }
  p.finish();
  const std::string text = out.text();
  EXPECT_EQ(count(text, "\n"), 11u) << text;  // step 1, then 100, 200 ... 1000
  EXPECT_EQ(count(text, "\r"), 0u) << text;
  EXPECT_EQ(count(text, "\033"), 0u) << text;
  EXPECT_EQ(text.substr(0, text.find('\n')), "[spin-up] step 1 of 1000    0 %  elapsed 0 s  left ~10 s  |  lift 0 N");
  EXPECT_NE(text.find("\n[spin-up] step 500 of 1000   50 %  elapsed 5 s  left ~5 s  |  lift 500 N\n"), std::string::npos) << text;
  EXPECT_TRUE(text.ends_with("[spin-up] step 1000 of 1000  100 %  took 10 s  |  lift 1000 N\n")) << text;
}

TEST(Progress, SlowWorkGetsALogLineEvery30SecondsEvenWithoutNewWork) {
  Capture out;
  double now = 0.0;
  Progress p({"mesh", "zone", 100}, {{out.fd(), ProgressMode::lines}}, [&] { return now; });
  now = 10;
  p.update(1);  // the first line
  now = 20;
  p.update(2);
  now = 30;
  p.update(3);
  now = 40;
  p.update(4);  // 30 s after the first
  now = 69;
  p.tick();
  now = 70;
  p.tick();     // 30 s after that: the estimate has grown with no zone done
  const std::string text = out.text();
  EXPECT_EQ(count(text, "\n"), 3u) << text;
  EXPECT_TRUE(text.ends_with("[mesh] zone 4 of 100    4 %  elapsed 1 min 10 s  left ~28 min 00 s\n")) << text;
}

TEST(Progress, QuietWritesNothing) {
  Capture out;
  double now = 0.0;
  Progress p({"flight", "step", 10}, {{out.fd(), ProgressMode::quiet}}, [&] { return now; });
  for (int k = 0; k <= 10; ++k, now += 40) p.update(k);
  p.finish("done");
  EXPECT_EQ(out.text(), "");
  EXPECT_EQ(flight::progress_mode_of(out.fd(), true), ProgressMode::quiet);
}

TEST(Progress, ModeIsTerminalOnlyForATerminalThatCanClearALine) {
  Capture file;
  EXPECT_EQ(flight::progress_mode_of(file.fd()), ProgressMode::lines);
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
  ASSERT_GE(master, 0);
  ASSERT_EQ(::grantpt(master), 0);
  ASSERT_EQ(::unlockpt(master), 0);
  const int terminal = ::open(::ptsname(master), O_RDWR | O_NOCTTY);
  ASSERT_GE(terminal, 0);
  const char* term = std::getenv("TERM");
  const std::string saved = term ? term : "";
  ::setenv("TERM", "xterm", 1);
  EXPECT_EQ(flight::progress_mode_of(terminal), ProgressMode::terminal);
  EXPECT_EQ(flight::progress_output(terminal).mode, ProgressMode::terminal);
  ::setenv("TERM", "dumb", 1);
  EXPECT_EQ(flight::progress_mode_of(terminal), ProgressMode::lines);
  if (term) ::setenv("TERM", saved.c_str(), 1); else ::unsetenv("TERM");
  ::close(terminal);
  ::close(master);
}

}  // namespace
