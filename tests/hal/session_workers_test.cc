// Trials in worlds of their own and in worker processes (hal::Session, session_unit.h,
// trial_workers.h): the streams are the same bytes for any number of workers, a trial's
// recording does not depend on the trials run before it, and a trial's error reaches the
// session as the same exception, whichever process ran it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "hal/session/protocol.h"
#include "hal/session/robot_transcript.h"
#include "hal/session/session.h"
#include "hal/session/trial_workers.h"
#include "tests/test_dir.h"

#include <csignal>

namespace grounded::hal {
namespace {

// Two objects, two trials each, the drop recorded with every sensor; a look at each object.
Protocol two_by_two(TrialOrder order) {
  const auto path = grounded::testing::test_dir() / "two_by_two.yaml";
  std::ofstream(path) << R"(protocol: two_by_two
objects: ch5
select: [red_bucket, red_bucket/flipped]
trials: 2
look_first: true
sequence:
  - grasp_block
  - position_above
  - {behaviour: drop_block, record: [audio, rgbd, proprio]}
)";
  Protocol p = load_protocol(path.string());
  p.order = order;
  return p;
}

struct Hasher {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  }
  template <typename T>
  void value(const T& v) { bytes(&v, sizeof v); }
  void mat(const cv::Mat& m) { bytes(m.data, m.total() * m.elemSize()); }
};

// Everything a trial recorded but its place on the session clock: times relative to its start.
std::uint64_t content_hash(const RecordedInteraction& r) {
  Hasher x;
  x.bytes(r.object.data(), r.object.size());
  x.bytes(r.behaviour.data(), r.behaviour.size());
  x.value(r.trial), x.value(r.attempt), x.value(r.seed), x.value(r.end_ns - r.start_ns);
  for (const auto& f : r.rgbd) x.value(f.time_ns - r.start_ns), x.mat(f.colour), x.mat(f.depth);
  x.value(r.audio.time_ns - r.start_ns), x.value(r.audio.sample_rate);
  x.bytes(r.audio.samples.data(), r.audio.samples.size() * sizeof(std::int16_t));
  for (const auto& p : r.proprio) {
    x.value(p.time_ns - r.start_ns);
    for (const Eigen::VectorXd* v : {&p.q, &p.dq, &p.tau, &p.hand}) x.bytes(v->data(), sizeof(double) * std::size_t(v->size()));
  }
  for (const auto& [name, c] : r.colours) x.bytes(name.data(), name.size()), x.value(c);
  x.value(r.grasp_assist_engaged);
  x.bytes(r.truth.label.data(), r.truth.label.size());
  x.value(r.truth.known), x.value(r.truth.block_inside), x.value(r.truth.block_off_table);
  x.bytes(r.truth.object_pose.matrix().data(), 16 * sizeof(double));
  x.bytes(r.truth.block_position.data(), 3 * sizeof(double));
  return x.h;
}

struct SessionRun {
  std::vector<RecordedInteraction> interactions;
  RobotTranscript transcript;
  SessionProgress progress;
  int workers = 0;
};

SessionRun run(TrialOrder order, int workers) {
  SessionRun out;
  SessionOptions o{.seed = 11, .transcript = &out.transcript, .workers = workers};
  Session session(two_by_two(order), o);
  out.workers = session.workers();
  RecordedInteraction r;
  while (session.next(r)) out.interactions.push_back(std::move(r));
  out.progress = session.progress();
  return out;
}

TEST(SessionWorkers, TheStreamsAndTheTranscriptAreTheSameBytesForAnyNumberOfWorkers) {
  const SessionRun one = run(TrialOrder::RoundRobin, 1), three = run(TrialOrder::RoundRobin, 3);
  EXPECT_EQ(one.workers, 0) << "one worker: the trials run in this process";
  EXPECT_EQ(three.workers, 3);
  ASSERT_EQ(one.interactions.size(), 6u);  // per object: its look, then a drop in each trial
  ASSERT_EQ(three.interactions.size(), one.interactions.size());
  for (std::size_t i = 0; i < one.interactions.size(); ++i) {
    const RecordedInteraction &a = one.interactions[i], &b = three.interactions[i];
    EXPECT_EQ(a.object + "/" + a.behaviour, b.object + "/" + b.behaviour) << i;
    EXPECT_EQ(a.start_ns, b.start_ns) << i;
    EXPECT_EQ(content_hash(a), content_hash(b)) << i << ": " << a.object << " " << a.behaviour;
    if (i > 0) {
      EXPECT_GE(a.start_ns, one.interactions[i - 1].end_ns) << "the session clock runs on across trials";
    }
  }
  EXPECT_TRUE(one.transcript.events == three.transcript.events) << "the robot transcript differs";
  EXPECT_GT(one.transcript.events.size(), 100u);
  EXPECT_EQ(one.progress.trials_done, 4);
  EXPECT_DOUBLE_EQ(one.progress.sim_seconds, three.progress.sim_seconds);
  EXPECT_GT(one.progress.sim_seconds, 4 * 5.0);
}

TEST(SessionWorkers, ATrialRecordsTheSameWhateverRanBeforeIt) {
  // Round robin runs red_bucket's second trial after the flipped bucket's first; object by
  // object, straight after its own first. Same trial, same seed: the same recording.
  const SessionRun rr = run(TrialOrder::RoundRobin, 2), obo = run(TrialOrder::ObjectByObject, 1);
  std::map<std::string, std::uint64_t> by_trial;
  for (const auto& r : rr.interactions) by_trial[r.object + "/" + std::to_string(r.trial) + "/" + r.behaviour] = content_hash(r);
  ASSERT_EQ(by_trial.size(), 6u);
  for (const auto& r : obo.interactions) {
    const std::string key = r.object + "/" + std::to_string(r.trial) + "/" + r.behaviour;
    ASSERT_TRUE(by_trial.count(key)) << key;
    EXPECT_EQ(by_trial[key], content_hash(r)) << key;
  }
  EXPECT_NE(rr.interactions[2].object, obo.interactions[2].object) << "the orders differ";
}

TEST(SessionWorkers, ATrialsErrorIsThrownAsItWouldBeInProcess) {
  auto error_at = [](int workers, std::size_t& taken) {
    Protocol p = two_by_two(TrialOrder::RoundRobin);
    p.sequence.push_back({"dance", {}});  // built in code: no file check stops it
    Session session(p, SessionOptions{.seed = 11, .workers = workers});
    RecordedInteraction r;
    taken = 0;
    try {
      while (session.next(r)) ++taken;
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::size_t in_process = 0, in_workers = 0;
  const std::string a = error_at(1, in_process), b = error_at(2, in_workers);
  EXPECT_EQ(a, "unknown behaviour 'dance'");
  EXPECT_EQ(b, a);
  EXPECT_EQ(in_workers, in_process);
}

TEST(TrialWorkers, AWorkerThatDiesIsAnErrorNamingItsUnitAndHowItEnded) {
  // Two workers: unit 0 comes back; the worker of unit 1 is killed before it writes anything.
  TrialWorkers workers(2, 3, [](std::size_t u) {
    if (u == 1) ::raise(SIGKILL);
    UnitResult r;
    r.end_ns = std::int64_t(u) + 1;
    r.skipped = "unit " + std::to_string(u);
    return r;
  });
  EXPECT_EQ(workers.take(0).skipped, "unit 0");
  try {
    workers.take(1);
    ADD_FAILURE() << "a dead worker's unit was taken";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("session worker 1 ended before its unit 1"), std::string::npos) << what;
    EXPECT_NE(what.find("killed by signal 9"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace grounded::hal
