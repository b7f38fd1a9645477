// hal::Protocol and hal::Session (issue 6): protocol files are checked with file:line errors; a
// session runs the protocol's trials in order, records exactly the behaviours and sensors it
// names, cut to each behaviour's span, and is deterministic for a seed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <utility>

#include "hal/session/protocol.h"
#include "hal/session/session.h"
#include "tests/test_dir.h"

namespace grounded::hal {
namespace {

std::string write_protocol(const std::string& name, const std::string& text) {
  const auto path = grounded::testing::test_dir() / (name + ".yaml");
  std::ofstream(path) << text;
  return path.string();
}

std::string error_of(const std::string& text) {
  try {
    load_protocol(write_protocol("bad", text));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// Each {text, want}: the protocol head + text fails to load with an error containing want.
void expect_errors(const std::string& head, std::initializer_list<std::pair<const char*, const char*>> bad) {
  for (const auto& [text, want] : bad) {
    const std::string error = error_of(head + text);
    EXPECT_NE(error.find(want), std::string::npos) << error;
  }
}

TEST(Protocol, ShippedProtocolsLoad) {
  for (const char* name : {"ch4", "ch4_novel", "ch5", "ch5_novel", "ch6"}) {
    const Protocol p = load_shipped_protocol(name);
    EXPECT_EQ(p.name, name);
    EXPECT_FALSE(p.sequence.empty());
  }
  const Protocol ch5 = load_shipped_protocol("ch5");
  EXPECT_EQ(ch5.trials, 100);
  EXPECT_EQ(ch5.order, TrialOrder::RoundRobin);
  ASSERT_EQ(ch5.sequence.size(), 10u);
  EXPECT_TRUE(ch5.sequence[0].record.empty());  // grasp block is not recorded
  EXPECT_TRUE(ch5.sequence[2].records(SensorKind::Audio));
  EXPECT_TRUE(ch5.sequence[3].record.empty()) << "the reach to the rim is not part of the grasp's interaction";
  EXPECT_EQ(ch5.sequence[4].behaviour, "grasp_object");
  EXPECT_TRUE(ch5.sequence[4].records(SensorKind::Audio));
  EXPECT_TRUE(ch5.sequence[5].record.empty()) << "nor the lift";
  EXPECT_TRUE(ch5.sequence[9].records(SensorKind::Rgbd));
  const Protocol ch6 = load_shipped_protocol("ch6");
  EXPECT_EQ(ch6.blocks.size(), 5u);
  EXPECT_EQ(ch6.record_trial, std::vector<SensorKind>{SensorKind::Camera});
}

TEST(Protocol, ErrorsNameTheLineAndTheField) {
  const std::string head = "protocol: p\nobjects: ch5\n";
  EXPECT_NE(error_of(head + "sequence: [grasp_block, juggle]\n").find("bad.yaml:3: sequence[1]: unknown behaviour 'juggle'"),
            std::string::npos)
      << error_of(head + "sequence: [grasp_block, juggle]\n");
  EXPECT_NE(error_of(head + "trials: many\nsequence: [look]\n").find(":3: trials: expected an integer"), std::string::npos);
  EXPECT_NE(error_of(head + "sequence:\n  - {behaviour: shake, record: [smell]}\n").find(":4: sequence[0].record[0]: unknown sensor 'smell'"),
            std::string::npos);
  const std::string misspelt = error_of(head + "sequnce: [look]\n");
  EXPECT_NE(misspelt.find(":3: sequnce: unknown key (the keys: behaviour_params, blocks, colours,"), std::string::npos)
      << misspelt;
  EXPECT_NE(misspelt.find(", sequence, "), std::string::npos) << misspelt;
  EXPECT_NE(error_of("objects: ch5\nsequence: [look]\n").find("protocol: missing"), std::string::npos);
  EXPECT_NE(error_of(head + "sequence: [look]\ncolours: {block: {h: [0, 200]}}\n").find("colours.block.h: bounds must lie in 0..179"),
            std::string::npos);
}

TEST(Protocol, DropSquareWidthForTheUniformKinds) {
  const std::string head = "protocol: p\nobjects: ch4\nsequence: [look]\n";
  const Protocol p = load_protocol(write_protocol("square", head + "drop_points: {kind: ch4, width: 0.3}\n"));
  EXPECT_EQ(p.drop_points.kind, DropPointSpec::Kind::Ch4);
  EXPECT_DOUBLE_EQ(p.drop_points.width_m, 0.3);
  const auto object = sim::load_shipped_object_set("ch4").front().spec;
  EXPECT_DOUBLE_EQ(drop_points(p.drop_points, object).half_extent_m, 0.15);
  EXPECT_DOUBLE_EQ(drop_points(load_shipped_protocol("ch4").drop_points, object).half_extent_m, 0.20) << "the thesis's 40 cm";
  EXPECT_DOUBLE_EQ(drop_points(load_shipped_protocol("ch6").drop_points, object).half_extent_m, 0.05) << "and 10 cm";
  expect_errors(head, {
      {"drop_points: {kind: ch5, width: 0.3}\n", ":4: drop_points.width: only for kinds ch4 and ch6"},
      {"drop_points: {kind: ch4, sd_per_width: 0.3}\n", ":4: drop_points.sd_per_width: only for kind ch5"},
      {"drop_points: {kind: ch4, widht: 0.3}\n", ":4: drop_points.widht: unknown key"},
      {"drop_points: {kind: ch6, width: 0}\n", ":4: drop_points.width: must be a side in metres"},
      {"drop_points: {kind: ch6, width: wide}\n", ":4: drop_points.width: expected a number (metres), got 'wide'"},
  });
}

TEST(Protocol, ZCamMountIsCheckedWithTheLineAndTheField) {
  const std::string head = "protocol: p\nobjects: ch5\nsequence: [look]\n";
  const Protocol p = load_protocol(write_protocol("mount", head + "zcam: {eye: [1.0, -0.1, 1.1], look_at: [0.55, -0.1, 0]}\n"));
  ASSERT_TRUE(p.zcam.has_value());
  EXPECT_EQ(p.zcam->eye, Eigen::Vector3d(1.0, -0.1, 1.1));
  EXPECT_EQ(p.zcam->look_at, Eigen::Vector3d(0.55, -0.1, 0));
  EXPECT_EQ(p.zcam_line, 4);
  EXPECT_FALSE(load_shipped_protocol("ch5").zcam.has_value()) << "chapter 5's ZCam is on the robot's head";
  expect_errors(head, {
      {"zcam: {eye: [1, 0, 1]}\n", ":4: zcam.look_at: missing"},
      {"zcam: {eye: [1, 0], look_at: [0, 0, 0]}\n", ":4: zcam.eye: expected [x, y, z] in metres"},
      {"zcam: {eye: [1, 0, up], look_at: [0, 0, 0]}\n", ":4: zcam.eye[2]: expected a number, got 'up'"},
      {"zcam: {eye: [1, 0, .nan], look_at: [0, 0, 0]}\n", ":4: zcam.eye[2]: must be finite"},
      {"zcam: {eye: [0.5, 0, 1], look_at: [0.5, 0, 0]}\n", ":4: zcam.look_at: the camera must not look straight up or down"},
      {"zcam: {eye: [0.5, 0, 1], look_at: [0.5, 0.01, 1]}\n", ":4: zcam.look_at: must be at least 5 cm from the eye"},
      {"zcam: {eye: [1, 0, 1], look_at: [0, 0, 0], fov: 60}\n", ":4: zcam.fov: unknown key (eye, look_at)"},
      {"zcam: [1, 0, 1]\n", ":4: zcam: expected {eye: [x, y, z], look_at: [x, y, z]}"},
  });
}

TEST(Protocol, BehaviourParamsAreCheckedWithTheLineAndTheField) {
  const std::string head = "protocol: p\nobjects: ch6\nsequence: [look]\n";
  const Protocol p =
      load_protocol(write_protocol("options", head + "behaviour_params:\n  grasp_object.lift: 0.06\n  wave.times: 3\n"));
  EXPECT_EQ(p.behaviour_params, (std::vector<std::string>{"grasp_object.lift=0.06", "wave.times=3"}));
  EXPECT_TRUE(load_shipped_protocol("ch5").behaviour_params.empty());
  expect_errors(head, {
      {"behaviour_params:\n  grasp_object.lfit: 0.06\n", ":5: behaviour_params.grasp_object.lfit: 'grasp_object.lfit=0.06': unknown behaviour field "
                                                 "'grasp_object.lfit' (grasp_object's fields: rim_inset, grasp_above_rim, "
                                                 "approach_above, lift, "},
      {"behaviour_params:\n  wave.period_s: 0\n", ":5: behaviour_params.wave.period_s: 'wave.period_s=0': must be > 0"},
      {"behaviour_params:\n  wave.period_s: [1]\n", ":5: behaviour_params.wave.period_s: expected a number"},
      {"behaviour_params: [grasp_object.lift=0.06]\n", ":4: behaviour_params: expected a mapping of behaviour.field: value"},
  });
}

TEST(Protocol, TheObjectGraspIsReachGraspLiftTogether) {
  const std::string head = "protocol: p\nobjects: ch5\n";
  EXPECT_NO_THROW(load_protocol(write_protocol("grasp3", head + "sequence: [reach_object, grasp_object, lift_object, shake]\n")));
  expect_errors(head, {
      {"sequence: [grasp_object, move_right]\n", ":3: sequence[0]: grasp_object: the object grasp is reach_object, grasp_object, lift_object"},
      {"sequence: [reach_object, grasp_object, move_right]\n", ":3: sequence[0]: reach_object:"},
      {"sequence:\n  - reach_object\n  - lift_object\n", ":4: sequence[0]: reach_object:"},
      {"sequence:\n  - look\n  - lift_object\n", ":5: sequence[1]: lift_object:"},
  });
  Protocol code = load_shipped_protocol("ch5");
  code.file.clear();
  code.sequence.erase(code.sequence.begin() + 3);  // reach_object
  try {
    Session s(code, SessionOptions{});
    ADD_FAILURE() << "a protocol built in code is checked too";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("protocol 'ch5': sequence[3]: grasp_object:"), std::string::npos) << e.what();
  }
}

TEST(Protocol, ColourRangesFromObjectColours) {
  const double d = sim::DomainRandomisation{}.colour_jitter;
  const ColourRange red = colour_range_for(0.80f, 0.08f, 0.06f, d);  // hue ~1 degree: wraps around 0
  EXPECT_GT(red.h_min, red.h_max);
  const ColourRange green = colour_range_for(0.10f, 0.55f, 0.15f, d);  // hue ~127 degrees = 63 in OpenCV units
  EXPECT_LE(green.h_min, 63);
  EXPECT_GE(green.h_max, 63);
  const ColourRange white = colour_range_for(0.95f, 0.95f, 0.95f, d);
  EXPECT_EQ(white.h_min, 0);
  EXPECT_EQ(white.h_max, 179);
  EXPECT_LT(white.s_max, 80);
  EXPECT_GT(white.v_min, 80);
}

// The same jitter of each linear channel tints a dark grey far more than a light one as the
// camera shows it (sRGB lifts dark channels), so a dark grey's band of saturation is wider; with
// no jitter every grey keeps the narrow band.
TEST(Protocol, AGreysSaturationBandTakesInItsColourJitter) {
  const float d = 0.03f;
  const ColourRange dark = colour_range_for(0.10f, 0.10f, 0.12f, d);  // the car trash can
  const CameraHsv corner = camera_hsv(0.10f - d, 0.10f - d, 0.12f + d, 1.0f);
  EXPECT_GT(corner.s, colour_range_for(0.10f, 0.10f, 0.12f, 0.0).s_max);  // lost with no margin for jitter
  EXPECT_TRUE(contains(dark, corner));
  EXPECT_EQ(colour_range_for(0.92f, 0.92f, 0.90f, d).s_max, colour_range_for(0.92f, 0.92f, 0.90f, 0.0).s_max);
  EXPECT_EQ(colour_range_for(0.10f, 0.10f, 0.12f, 0.0).s_max, 46);  // 0.18
  EXPECT_EQ(dark.s_max, 91);  // its most tinted corner (0.30) + 0.05, of 255
}

// Two objects, one trial each, the drop and the grasp recorded: the interactions arrive in
// protocol order with the sensors asked for, sized by the behaviours' durations.
Protocol small_protocol() {
  Protocol p = load_protocol(write_protocol("small", R"(protocol: small
objects: ch5
select: [red_bucket, red_bucket/flipped]
trials: 1
drop_points: {kind: ch5, sd_per_width: 0}
look_first: true
sequence:
  - grasp_block
  - position_above
  - {behaviour: drop_block, record: [audio, rgbd, proprio]}
  - reach_object
  - {behaviour: grasp_object, record: [audio]}
  - lift_object
)"));
  return p;
}

TEST(Session, RecordsTheNamedBehavioursAndSensorsInOrder) {
  Session session(small_protocol(), SessionOptions{.seed = 3});
  EXPECT_FALSE(session.background().colour.empty());
  std::vector<RecordedInteraction> got;
  RecordedInteraction r;
  while (session.next(r)) got.push_back(std::move(r));
  ASSERT_EQ(got.size(), 6u);  // per object: look, drop_block, grasp_object
  const char* order[][2] = {{"red_bucket", "look"}, {"red_bucket", "drop_block"}, {"red_bucket", "grasp_object"},
                            {"red_bucket/flipped", "look"}, {"red_bucket/flipped", "drop_block"},
                            {"red_bucket/flipped", "grasp_object"}};
  for (size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].object, order[i][0]) << i;
    EXPECT_EQ(got[i].behaviour, order[i][1]) << i;
    EXPECT_EQ(got[i].trial, 0);
    if (i > 0) {
      EXPECT_GE(got[i].start_ns, got[i - 1].end_ns) << "interactions overlap";
    }
  }
  const RecordedInteraction& drop = got[1];
  const double span_s = double(drop.end_ns - drop.start_ns) * 1e-9;
  EXPECT_NEAR(span_s, 1.5, 0.01);                                        // DropBlockOptions::settle_s
  EXPECT_NEAR(double(drop.rgbd.size()), span_s * 20, 1.5);                 // ZCam 20 fps
  EXPECT_NEAR(double(drop.audio.samples.size()), span_s * 44100, 0.01 * 44100);
  EXPECT_NEAR(double(drop.proprio.size()), span_s * 500, 2);
  for (const auto& f : drop.rgbd) {
    EXPECT_GE(f.time_ns, drop.start_ns);
    EXPECT_LE(f.time_ns, drop.end_ns);
    EXPECT_EQ(f.colour.cols, 640);
    EXPECT_EQ(f.depth.cols, 320);
  }
  EXPECT_TRUE(got[2].rgbd.empty()) << "grasp_object records audio only";
  EXPECT_NEAR(double(got[2].end_ns - got[2].start_ns) * 1e-9, 1.0, 0.01)
      << "the grasp's interaction is the hand closing (GraspObjectOptions::close_s), not the reach or the lift";
  EXPECT_FALSE(got[2].audio.samples.empty());
  EXPECT_EQ(got[0].rgbd.size(), 1u) << "look takes one still frame";
  // Dropped straight above the centre (s.d. 0): inside the upright bucket, not the flipped one.
  EXPECT_TRUE(drop.truth.block_inside);
  EXPECT_FALSE(got[4].truth.block_inside);
  EXPECT_EQ(drop.truth.label, "container");
  EXPECT_EQ(got[4].truth.label, "non-container");
  EXPECT_EQ(session.progress().trials_done, 2);
  EXPECT_TRUE(drop.colours.count("block") && drop.colours.count("object"));
}

// The session hands its trackers the band its own experimenter's colour jitter calls for: the car
// trash can's, not the narrow one of an unjittered grey.
TEST(Session, GivesTheTrackersColoursThatTakeInItsExperimentersJitter) {
  Session session(load_protocol(write_protocol("look_car", R"(protocol: look_car
objects: ch5
select: [car_trash_can]
trials: 1
look_first: false
sequence:
  - {behaviour: look, record: [rgbd]}
)")),
                  SessionOptions{.seed = 3});
  RecordedInteraction r;
  ASSERT_TRUE(session.next(r));
  ASSERT_TRUE(r.colours.count("object"));
  EXPECT_EQ(r.colours.at("object").s_max, 91);  // Protocol.AGreysSaturationBandTakesInItsColourJitter
}

std::uint64_t hash_interactions(std::uint64_t seed, const Protocol& protocol = small_protocol()) {
  Session session(protocol, SessionOptions{.seed = seed});
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](const void* p, size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  };
  RecordedInteraction r;
  while (session.next(r)) {
    for (const auto& f : r.rgbd) {
      mix(f.colour.data, f.colour.total() * f.colour.elemSize());
      mix(f.depth.data, f.depth.total() * f.depth.elemSize());
    }
    mix(r.audio.samples.data(), r.audio.samples.size() * sizeof(std::int16_t));
    for (const auto& p : r.proprio) mix(p.q.data(), sizeof(double) * size_t(p.q.size()));
  }
  return h;
}

TEST(Session, SameSeedSameSensorBytes) {
  const std::uint64_t a = hash_interactions(5);
  EXPECT_EQ(a, hash_interactions(5));
  EXPECT_NE(a, hash_interactions(6));
}

TEST(Session, BuildsOnlyTheCamerasItsProtocolRecords) {
  const Protocol zcam_only = small_protocol();
  Protocol both = small_protocol();
  ASSERT_EQ(both.sequence[4].behaviour, "grasp_object");
  both.sequence[4].record.push_back(SensorKind::Camera);  // the head cameras too, while the hand closes
  {
    Session s(zcam_only, SessionOptions{.seed = 5});
    EXPECT_NE(s.binding().robot().rgbd(), nullptr);
    EXPECT_EQ(s.binding().robot().camera(0), nullptr) << "nothing records the head cameras: none rendered";
  }
  {
    Session s(both, SessionOptions{.seed = 5});
    EXPECT_NE(s.binding().robot().camera(0), nullptr);
    EXPECT_NE(s.binding().robot().camera(1), nullptr);
  }
  // Each camera's frames depend on its own seed and index: the ZCam's, the audio and the joints
  // are the same bytes whether the head cameras exist or not.
  EXPECT_EQ(hash_interactions(5, zcam_only), hash_interactions(5, both));
}

std::string session_error(const Protocol& p) {
  try {
    Session s(p, SessionOptions{});
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Session, UnknownObjectOrBlockNamesTheFileLineAndField) {
  Protocol p = small_protocol();
  p.objects.push_back("red_buckett");
  EXPECT_NE(session_error(p).find("small.yaml:3: select: no object 'red_buckett'"), std::string::npos) << session_error(p);
  p = small_protocol();
  p.blocks = {"tenis_ball"};
  EXPECT_NE(session_error(p).find("blocks (a session's subset): no block 'tenis_ball'"), std::string::npos)
      << session_error(p);
}

}  // namespace
}  // namespace grounded::hal
