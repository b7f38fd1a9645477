// What a run prints while it runs: a status line on a terminal that notes never garble, and in a
// log file a line a minute, with the last state at the end.
#include "engine/progress_display.h"

#include <gtest/gtest.h>

#include <string>

#include "tests/engine/test_util.h"

namespace grounded {
namespace {

using namespace std::chrono_literals;

// A display writing into `out`, on a clock the test steps.
struct Fixture {
  std::string out;
  ProgressDisplay::Clock::time_point t{};
  ProgressDisplay display(ProgressDisplay::Mode mode, int width = 60) {
    ProgressDisplay::Options o;
    o.mode = mode;
    o.width = width;
    o.write = [this](std::string_view s) { out += s; };
    o.now = [this] { return t; };
    return ProgressDisplay(std::move(o));
  }
};

constexpr std::string_view kClear = "\r\033[K";

TEST(ProgressDisplay, OnATerminalANoteClearsTheStatusLineAndItIsDrawnAgainBelow) {
  Fixture f;
  auto d = f.display(ProgressDisplay::Mode::Terminal);
  d.status("grounded", "0/3 nodes done, 0.0 s");
  d.status("session", "trial 1/4");
  f.out.clear();
  d.note("tracker", "feature 'block' never seen");
  EXPECT_EQ(f.out, std::string(kClear) + "[tracker] feature 'block' never seen\n" + std::string(kClear) +
                       "[grounded] session: trial 1/4 | 0/3 nodes done, 0.0 s");
  f.out.clear();
  d.finish();
  EXPECT_EQ(f.out, kClear);  // nothing is left on the line for what is printed next
  d.status("session", "trial 2/4");
  EXPECT_EQ(f.out, kClear);
}

TEST(ProgressDisplay, OnATerminalTheLineIsRedrawnAtMostEveryHalfSecondAndCutToTheWidth) {
  Fixture f;
  auto d = f.display(ProgressDisplay::Mode::Terminal, 30);
  d.status("session", "trial 1/40");
  f.out.clear();
  f.t += 100ms;
  d.status("session", "trial 2/40");
  EXPECT_EQ(f.out, "");  // too soon
  f.t += 400ms;
  d.status("session", "trial 3/40, 0.65 trials/s, 34 s left");
  // 29 columns, one short of the width (a full line wraps on some terminals), the last 3 "...".
  EXPECT_EQ(f.out, std::string(kClear) + "[grounded] session: trial ...");
  f.out.clear();
  d.status("session", "");
  f.t += 1s;
  d.status("other", "");  // nothing left to show: the line is cleared, not drawn empty
  EXPECT_EQ(f.out, kClear);
}

TEST(ProgressDisplay, InALogEachStatusIsALineAMinuteAndTheLastOneComesAtTheEnd) {
  Fixture f;
  auto d = f.display(ProgressDisplay::Mode::Lines);
  d.status("session", "trial 1/2000");  // the first, at once
  for (int i = 2; i <= 100; ++i) {
    f.t += 1s;
    d.status("session", "trial " + std::to_string(i) + "/2000");
  }
  d.note("tracker", "feature 'block' never seen");
  d.status("session", "");
  d.status("session", "trial 101/2000");
  d.finish();
  EXPECT_EQ(f.out,
            "[session] trial 1/2000\n"
            "[session] trial 61/2000\n"  // 60 s after the first
            "[tracker] feature 'block' never seen\n"
            "[session] trial 101/2000\n");  // not printed for 40 s: the end prints it
}

TEST(ProgressDisplay, QuietPrintsNothingButAQuestionForTheOperator) {
  Fixture f;
  auto d = f.display(ProgressDisplay::Mode::Off);
  d.status("session", "trial 1/4");
  d.note("tracker", "feature 'block' never seen");
  d.finish();
  EXPECT_EQ(f.out, "");
  d.begin_question("[operator] put the block back ");
  d.end_question();
  EXPECT_EQ(f.out, "[operator] put the block back ");
}

// A warning is a note that quiet does not silence: on a terminal it clears the status line as a
// note does, and with the display off (--quiet) it is the one line printed.
TEST(ProgressDisplay, AWarningIsPrintedInEveryModeQuietIncluded) {
  for (const auto mode : {ProgressDisplay::Mode::Off, ProgressDisplay::Mode::Lines, ProgressDisplay::Mode::Terminal}) {
    Fixture f;
    auto d = f.display(mode);
    d.status("session", "trial 1/4");
    d.note("tracker", "feature 'block' never seen");
    f.out.clear();
    d.warn("session", "wam: SCHED_FIFO 50 not permitted");
    const std::string line = "[session] warning: wam: SCHED_FIFO 50 not permitted\n";
    if (mode == ProgressDisplay::Mode::Terminal)
      EXPECT_EQ(f.out, std::string(kClear) + line + std::string(kClear) + "[grounded] session: trial 1/4");
    else
      EXPECT_EQ(f.out, line);
    d.finish();
    f.out.clear();
    d.warn("session", "wam: cycle thread ran 9 cycles, 2 overruns");  // after the run's display ended
    EXPECT_EQ(f.out, "[session] warning: wam: cycle thread ran 9 cycles, 2 overruns\n");
  }
}

// A node's note and warning through a run (Context::note, Context::warn): with the display off
// (--quiet) only the warning, under the node's name.
TEST(ProgressDisplay, QuietRunShowsANodesWarningButNotItsNote) {
  for (const auto mode : {ProgressDisplay::Mode::Off, ProgressDisplay::Mode::Lines}) {
    Fixture f;
    auto d = f.display(mode);
    const auto dir = testing::temp_dir("progress-tell");
    RunRequest req;
    req.graph_path = testing::write_graph(dir, R"(graph: tell
nodes:
  - {id: count, type: test.Counter, params: {count: 3}, outputs: {out: n}}
  - {id: tell, type: test.Tell, params: {note: feature never seen, warning: cycle ran late}, inputs: {in: n}}
)");
    req.output_dir = dir / "out";
    req.progress = &d;
    const RunOutcome out = run_graph_file(req);
    ASSERT_TRUE(out.ok()) << out.diagnostics.to_string();
    EXPECT_NE(f.out.find("[tell] warning: cycle ran late\n"), std::string::npos) << f.out;
    EXPECT_EQ(f.out.find("[tell] feature never seen\n") != std::string::npos, mode == ProgressDisplay::Mode::Lines) << f.out;
  }
}

TEST(ProgressDisplay, AQuestionClearsTheStatusLineWhichWaitsForTheAnswer) {
  Fixture f;
  auto d = f.display(ProgressDisplay::Mode::Terminal);
  d.status("session", "trial 1/4");
  f.out.clear();
  d.begin_question("[operator] reset the object ");
  f.t += 1s;
  d.status("session", "trial 2/4");  // the operator is still reading
  EXPECT_EQ(f.out, std::string(kClear) + "[operator] reset the object ");
  f.out.clear();
  d.end_question();
  EXPECT_EQ(f.out, std::string(kClear) + "[grounded] session: trial 2/4");
}

}  // namespace
}  // namespace grounded
