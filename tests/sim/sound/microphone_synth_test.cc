// The microphone model: silence, rattles, material decay, onset timing, distance, streaming
// determinism, and the WAV a person can listen to.
#include "sim/sound/microphone_synth.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <numeric>
#include <string>
#include <yaml-cpp/yaml.h>

#include "sim/render/counter_rng.h"
#include "sim/sound/modal_model.h"
#include "sim/sound/wav_writer.h"

namespace grounded::sim {
namespace {

constexpr double kRate = 44100;

// The modal parameters the project ships (graphs/materials.yaml, the physics' materials file),
// so that these tests also check that the shipped materials sound as they should.
SoundMaterial sound_preset(const std::string& name) {
  static const YAML::Node materials = YAML::LoadFile(std::string(GROUNDED_SOURCE_DIR) + "/graphs/materials.yaml")["materials"];
  const YAML::Node s = materials[name]["sound"];
  if (!s) throw std::invalid_argument("graphs/materials.yaml: no sound for material '" + name + "'");
  return {s["f0_hz"].as<double>(), s["damping"].as<double>(), s["gain"].as<double>(), s["modes"].as<int>()};
}

MicrophoneOptions quiet_room() {
  MicrophoneOptions o;
  o.room.enabled = false;
  return o;
}

// A block (body 2, plastic, 5 cm) hitting a container (body 1) 0.5 m in front of the microphone.
ContactEvent impact(double t, double impulse, const char* container = "plastic", double container_size = 0.25) {
  ContactEvent e;
  e.time_s = t;
  e.normal_impulse = impulse;
  e.body_a = 1;
  e.body_b = 2;
  e.material_a = sound_preset(container);
  e.material_b = sound_preset("plastic");
  e.size_a_m = container_size;
  e.size_b_m = 0.05;
  e.position_world = MicrophoneOptions{}.position_world + Eigen::Vector3d(0.5, 0, 0);
  return e;
}

std::vector<float> render(MicrophoneSynth& synth, double until) {
  std::vector<float> out;
  synth.render_until(until, out);
  return out;
}

double rms(const std::vector<float>& x, std::size_t from = 0, std::size_t to = SIZE_MAX) {
  to = std::min(to, x.size());
  double s = 0;
  for (std::size_t i = from; i < to; ++i) s += static_cast<double>(x[i]) * x[i];
  return std::sqrt(s / static_cast<double>(to - from));
}

// Time (s) after the peak for the 5 ms RMS envelope to fall 40 dB below its maximum.
double decay_time_40db(const std::vector<float>& x) {
  const std::size_t w = static_cast<std::size_t>(0.005 * kRate);
  std::vector<double> env;
  for (std::size_t i = 0; i + w <= x.size(); i += w) env.push_back(rms(x, i, i + w));
  const std::size_t peak = std::max_element(env.begin(), env.end()) - env.begin();
  for (std::size_t k = peak; k < env.size(); ++k)
    if (env[k] < env[peak] * 0.01) return (k - peak) * 0.005;
  return env.size() * 0.005;
}

TEST(MicrophoneSynth, NoEventsGivesOnlyRoomNoiseAtItsLevel) {
  MicrophoneSynth synth;  // room noise on
  const std::vector<float> x = render(synth, 2.0);
  ASSERT_EQ(x.size(), 88200u);
  const double level = rms(x);
  const double expected = RoomNoise(RoomNoiseOptions{}, kRate, 0).expected_rms();
  EXPECT_NEAR(level, expected, 0.15 * expected);
  EXPECT_NEAR(20 * std::log10(level), -53, 1);  // a quiet lab: about -53 dBFS
  const float peak = *std::max_element(x.begin(), x.end(), [](float a, float b) { return std::fabs(a) < std::fabs(b); });
  EXPECT_LT(std::fabs(peak), 10 * level);
  // With the room switched off, nothing at all.
  MicrophoneSynth silent(quiet_room());
  const std::vector<float> y = render(silent, 0.5);
  EXPECT_TRUE(std::all_of(y.begin(), y.end(), [](float v) { return v == 0.f; }));
}

TEST(MicrophoneSynth, RattleIsFarLouderThanNothingTouching) {
  // A block rattling in a plastic bucket: an impact every 20-60 ms for 2 s.
  std::vector<ContactEvent> rattle;
  SplitMix64 rng(5);
  for (double t = 0.05; t < 2.0; t += 0.02 + 0.04 * (0.5 + 0.5 * rng.uniform_pm1()))
    rattle.push_back(impact(t, 0.01 + 0.02 * (0.5 + 0.5 * rng.uniform_pm1())));
  MicrophoneSynth quiet, loud;
  loud.push(rattle);
  const double e_none = rms(render(quiet, 2.0)), e_rattle = rms(render(loud, 2.0));
  EXPECT_GT(e_rattle, 10 * e_none);  // > 20 dB: energy > 100x
  std::printf("rattle %.1f dBFS, nothing %.1f dBFS\n", 20 * std::log10(e_rattle), 20 * std::log10(e_none));
  EXPECT_EQ(loud.stats().excitations, 2 * static_cast<std::int64_t>(rattle.size()));
}

TEST(MicrophoneSynth, MetalRingsLongerThanPlasticLongerThanWicker) {
  double decay[3];
  const char* materials[3] = {"metal", "plastic", "wicker"};
  for (int m = 0; m < 3; ++m) {
    ContactEvent e = impact(0.01, 0.05, materials[m], 0.3);
    e.material_b.modes = 0;  // the container alone
    MicrophoneSynth synth(quiet_room());
    synth.push(std::span(&e, 1));
    decay[m] = decay_time_40db(render(synth, 3.0));
  }
  EXPECT_GT(decay[0], 0.5);  // a metal can rings for the better part of a second or more
  EXPECT_LT(decay[2], 0.1);   // a wicker basket is a dull thud
  EXPECT_GT(decay[0], 4 * decay[1]);
  EXPECT_GT(decay[1], 2 * decay[2]);
}

TEST(MicrophoneSynth, OnsetIsPlacedWithinOneSampleIncludingPropagationDelay) {
  for (double t : {0.0123456, 0.25, 0.3333333}) {
    ContactEvent e = impact(t, 0.02);
    MicrophoneSynth synth(quiet_room());
    synth.push(std::span(&e, 1));
    const std::vector<float> x = render(synth, t + 0.05);
    const double arrival = t + 0.5 / 343.0;  // 0.5 m from the microphone
    const std::size_t expected = static_cast<std::size_t>(std::ceil(arrival * kRate - 1e-7));
    const std::size_t first = std::find_if(x.begin(), x.end(), [](float v) { return v != 0.f; }) - x.begin();
    EXPECT_EQ(first, expected) << "t = " << t;
    EXPECT_LE(first / kRate - arrival, 1 / kRate);
    EXPECT_GE(first / kRate - arrival, 0);
  }
  // Moving the onset by exactly one sample moves the waveform by one sample.
  ContactEvent a = impact(0.1, 0.02), b = impact(0.1 + 1 / kRate, 0.02);
  MicrophoneSynth sa(quiet_room()), sb(quiet_room());
  sa.push(std::span(&a, 1));
  sb.push(std::span(&b, 1));
  const std::vector<float> xa = render(sa, 0.2), xb = render(sb, 0.2);
  double max_diff = 0, max_abs = 0;
  for (std::size_t i = 4500; i + 1 < xa.size(); ++i) {
    max_diff = std::max(max_diff, std::fabs(static_cast<double>(xb[i + 1]) - xa[i]));
    max_abs = std::max(max_abs, std::fabs(static_cast<double>(xa[i])));
  }
  EXPECT_LT(max_diff, 1e-4 * max_abs);
}

TEST(MicrophoneSynth, DistanceAttenuatesAsOneOverR) {
  double level[2];
  for (int k = 0; k < 2; ++k) {
    const ContactEvent e = impact(0.01, 0.02);
    MicrophoneOptions o = quiet_room();
    o.position_world = e.position_world + Eigen::Vector3d(0, k == 0 ? 0.5 : 2.0, 0);
    MicrophoneSynth synth(o);
    synth.push(std::span(&e, 1));
    level[k] = rms(render(synth, 0.5));
  }
  EXPECT_NEAR(level[0] / level[1], 4.0, 0.01);
}

// Power of x at frequency f (Goertzel), normalised by length.
double power_at(const std::vector<float>& x, double f) {
  const double w = 2 * std::numbers::pi * f / kRate, c = 2 * std::cos(w);
  double s1 = 0, s2 = 0;
  for (float v : x) {
    const double s0 = v + c * s1 - s2;
    s2 = s1;
    s1 = s0;
  }
  return (s1 * s1 + s2 * s2 - c * s1 * s2) / static_cast<double>(x.size() * x.size());
}

TEST(MicrophoneSynth, LargerBodiesRingLower) {
  const double f_small = sound_preset("metal").f0_hz;  // lowest mode of a 0.1 m metal body
  for (double size : {0.1, 0.3}) {
    ContactEvent e = impact(0.0, 0.05, "metal", size);
    e.material_b.modes = 0;
    MicrophoneSynth synth(quiet_room());
    synth.push(std::span(&e, 1));
    const std::vector<float> x = render(synth, 1.0);
    const double lowest = f_small * 0.1 / size;
    EXPECT_GT(power_at(x, lowest), 1000 * power_at(x, size == 0.1 ? f_small / 3 : f_small * 1.05)) << size;
  }
}

TEST(MicrophoneSynth, RestingContactIsSilentScrapingIsNot) {
  // The block lands (0.02 N*s) and then rests: every 1 ms step reports the same impulse m g dt.
  std::vector<ContactEvent> resting;
  resting.push_back(impact(0.0, 0.02));
  for (int k = 1; k < 1000; ++k) resting.push_back(impact(0.001 * k, 0.05 * 9.81 * 0.001));
  std::vector<ContactEvent> sliding = resting, fast = resting;
  for (std::size_t k = 1; k < sliding.size(); ++k) sliding[k].sliding_speed = 0.1, fast[k].sliding_speed = 0.5;
  MicrophoneSynth rest(quiet_room()), slide(quiet_room()), slide_fast(quiet_room());
  std::vector<float> out_rest, out_slide, out_fast;
  for (std::size_t k = 0; k < resting.size(); ++k) {  // step by step, as the physics does
    rest.push(std::span(&resting[k], 1));
    slide.push(std::span(&sliding[k], 1));
    slide_fast.push(std::span(&fast[k], 1));
    rest.render_until(0.001 * (k + 1), out_rest);
    slide.render_until(0.001 * (k + 1), out_slide);
    slide_fast.render_until(0.001 * (k + 1), out_fast);
  }
  EXPECT_EQ(rest.stats().excitations, 2);  // only the landing (both bodies)
  // 0.6-1.0 s: the landing has died out; resting is silent, sliding hisses, faster is louder.
  const std::size_t from = 26460, to = 44100;
  EXPECT_LT(rms(out_rest, from, to), 1e-5);
  EXPECT_GT(rms(out_slide, from, to), 1e-3);
  EXPECT_GT(rms(out_fast, from, to), 3 * rms(out_slide, from, to));
  // Brighter when faster: more zero crossings per second.
  const auto crossings = [&](const std::vector<float>& x) {
    int n = 0;
    for (std::size_t i = from; i + 1 < to; ++i) n += (x[i] < 0) != (x[i + 1] < 0);
    return n;
  };
  EXPECT_GT(crossings(out_fast), 1.3 * crossings(out_slide));
  // The scraping stops within a few milliseconds once contact ends.
  const std::vector<float> after = render(slide, 1.1);
  EXPECT_LT(rms(after, 882, after.size()), 1e-6);
}

TEST(MicrophoneSynth, BitIdenticalAcrossChunkingAndRunsDifferentWithSeed) {
  std::vector<ContactEvent> events;
  SplitMix64 rng(11);
  for (int k = 0; k < 300; ++k) {
    ContactEvent e = impact(0.0033 * k + 0.0004 * (1 + rng.uniform_pm1()), 0.001 + 0.01 * (1 + rng.uniform_pm1()),
                            k % 3 == 0 ? "metal" : "plastic");
    e.sliding_speed = k % 5 == 0 ? 0.2 : 0.0;
    events.push_back(e);
  }
  const auto run = [&](std::uint64_t seed, std::vector<double> cuts) {
    MicrophoneOptions o;
    o.seed = seed;
    MicrophoneSynth synth(o);
    std::vector<std::int16_t> out;
    std::size_t next = 0;
    for (double cut : cuts) {
      while (next < events.size() && events[next].time_s < cut) synth.push(std::span(&events[next++], 1));
      synth.render_until(cut, out);
    }
    return out;
  };
  std::vector<double> one_call = {1.2}, per_step, ragged;
  for (int k = 1; k <= 1200; ++k) per_step.push_back(0.001 * k);
  for (double t = 0.00007; t < 1.2; t += 0.0031 + 0.002 * std::sin(t * 91)) ragged.push_back(t);
  ragged.push_back(1.2);
  const std::vector<std::int16_t> a = run(1, one_call), b = run(1, per_step), c = run(1, ragged), d = run(1, one_call);
  ASSERT_EQ(a.size(), 52920u);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, c);
  EXPECT_EQ(a, d);
  EXPECT_NE(a, run(2, one_call));  // the room and scraping noise follow the seed
}

TEST(MicrophoneSynth, DecayedModesAreCulled) {
  ContactEvent e = impact(0.0, 0.05, "wicker", 0.3);
  MicrophoneSynth synth(quiet_room());
  synth.push(std::span(&e, 1));
  render(synth, 0.005);
  EXPECT_GE(synth.stats().active_modes, 8);
  render(synth, 1.0);
  EXPECT_EQ(synth.stats().active_modes, 0);
  const std::int64_t cost = synth.stats().mode_samples;
  render(synth, 10.0);
  EXPECT_EQ(synth.stats().mode_samples, cost);  // silence costs no mode updates
}

TEST(MicrophoneSynth, CostIsSoundingModesTimesSamples) {
  // Between cull points (every 512 samples) the synthesiser updates exactly the sounding modes,
  // once per sample: the cost follows what rings, not how many bodies or events there were.
  MicrophoneSynth synth(quiet_room());
  ContactEvent first = impact(0.0, 0.05, "metal", 0.3);
  synth.push(std::span(&first, 1));
  render(synth, 1023.5 / kRate);  // samples 0..1023
  std::int64_t before = synth.stats().mode_samples;
  render(synth, 1535.5 / kRate);  // 1024..1535, after the cull at 1024
  const int one_body = synth.stats().active_modes;
  ASSERT_GE(one_body, 8);
  EXPECT_EQ(synth.stats().mode_samples - before, std::int64_t{one_body} * 512);
  // A second, identical body struck now adds its own modes, and only those.
  ContactEvent second = impact(1536.0 / kRate, 0.05, "metal", 0.3);
  second.body_a = 3, second.body_b = 4;
  synth.push(std::span(&second, 1));
  render(synth, 2047.5 / kRate);
  before = synth.stats().mode_samples;
  render(synth, 2559.5 / kRate);
  const int two_bodies = synth.stats().active_modes;
  EXPECT_EQ(synth.stats().mode_samples - before, std::int64_t{two_bodies} * 512);
  EXPECT_GT(two_bodies, one_body + one_body / 2);
  EXPECT_LE(two_bodies, 2 * (one_body + 2 * sound_preset("plastic").modes));
}

TEST(MicrophoneSynth, LoudImpactsAreLimitedNotWrapped) {
  ContactEvent e = impact(0.01, 50.0, "metal", 0.3);
  e.position_world = MicrophoneOptions{}.position_world;
  MicrophoneSynth a(quiet_room()), b(quiet_room());
  a.push(std::span(&e, 1));
  b.push(std::span(&e, 1));
  std::vector<std::int16_t> pcm;
  std::vector<float> x;
  a.render_until(0.2, pcm);
  b.render_until(0.2, x);
  EXPECT_GT(a.stats().limited_samples, 100);
  ASSERT_EQ(pcm.size(), x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    ASSERT_LE(std::fabs(x[i]), 1.0f);
    ASSERT_EQ(pcm[i], std::lround(x[i] * 32767.0)) << i;  // no wrap-around into the other sign
  }
  EXPECT_GT(*std::max_element(pcm.begin(), pcm.end()), 29000);
}

TEST(MicrophoneSynth, LateEventsPlayAtOnceAndAreCounted) {
  MicrophoneSynth synth(quiet_room());
  render(synth, 0.5);
  ContactEvent e = impact(0.1, 0.02);
  synth.push(std::span(&e, 1));
  const std::vector<float> x = render(synth, 0.6);
  EXPECT_EQ(synth.stats().late_events, 2);  // both bodies' excitations
  EXPECT_GT(rms(x, 0, 100), 1e-4);  // starts at once (sample 0 itself is sin(0) = 0)
}

TEST(MicrophoneSynth, RejectsBadInputNamingTheField) {
  MicrophoneSynth synth;
  std::vector<ContactEvent> events = {impact(0.1, 0.01), impact(0.1, std::nan(""))};
  try {
    synth.push(events);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("events[1].normal_impulse"), std::string::npos) << e.what();
  }
  EXPECT_EQ(synth.stats().events, 0);  // nothing of the bad call was queued
  events[1] = impact(0.1, 0.01);
  events[1].material_b.f0_hz = -5;
  EXPECT_THROW(synth.push(events), std::invalid_argument);
  events[1].material_b = sound_preset("plastic");
  events[1].sliding_speed = -1;
  EXPECT_THROW(synth.push(events), std::invalid_argument);
  MicrophoneOptions bad;
  bad.sample_rate_hz = 44100.5;
  EXPECT_THROW(MicrophoneSynth{bad}, std::invalid_argument);
}

TEST(ModalModel, ModesFollowMaterialAndSize) {
  const SoundMaterial metal{650, 4, 0.9, 24};
  const auto small = body_modes(metal, 0.1, Eigen::Vector3d::Zero(), 16000);
  const auto big = body_modes(metal, 0.3, Eigen::Vector3d::Zero(), 16000);
  ASSERT_FALSE(small.empty());
  EXPECT_DOUBLE_EQ(small[0].frequency_hz, metal.f0_hz);
  EXPECT_DOUBLE_EQ(big[0].frequency_hz, metal.f0_hz / 3);
  EXPECT_DOUBLE_EQ(small[0].decay_per_s, metal.damping);
  for (const Mode& m : small) EXPECT_LT(m.frequency_hz, 16000);
  double sum = 0;
  for (const Mode& m : big) sum += m.gain;
  EXPECT_NEAR(sum, metal.gain, 1e-12);
  EXPECT_DOUBLE_EQ(contact_pulse_gain(0, 0.001), 1.0);
  EXPECT_NEAR(contact_pulse_gain(1000, 0.001), 0.5, 1e-9);
  EXPECT_LT(contact_pulse_gain(3000, 0.001), 0.02);
}

TEST(MicrophoneSynth, WritesAWavOfABlockDroppedIntoABucket) {
  // A 50 g block falls 0.15 m into a plastic bucket (v = 1.7 m/s): it bounces with restitution
  // 0.4, then slides briefly across the bottom and comes to rest.
  std::vector<ContactEvent> events;
  double t = 0.3, v = 1.7;
  for (int bounce = 0; bounce < 5; ++bounce) {
    events.push_back(impact(t, 0.05 * v * 1.4));
    v *= 0.4;
    t += 2 * v / 9.81;
  }
  for (int k = 0; k < 150; ++k) {
    ContactEvent e = impact(t + 0.001 * k, 0.05 * 9.81 * 0.001);
    e.sliding_speed = 0.15 * (1 - k / 150.0);
    events.push_back(e);
  }
  MicrophoneSynth synth;
  synth.push(events);
  std::vector<std::int16_t> pcm;
  synth.render_until(1.5, pcm);
  const std::filesystem::path dir = std::filesystem::path(GROUNDED_BINARY_DIR) / "sim_sensors";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "drop_block_in_bucket.wav").string();
  write_wav_pcm16(path, pcm, 44100);
  const WavPcm16 back = read_wav_pcm16(path);
  EXPECT_EQ(back.sample_rate_hz, 44100);
  EXPECT_EQ(back.samples, pcm);
  EXPECT_EQ(std::filesystem::file_size(path), 44 + 2 * pcm.size());
  // The drop is clearly audible above the room: the loudest 10 ms is > 30 dB above the first 0.25 s.
  std::vector<float> f(pcm.begin(), pcm.end());
  double loudest = 0;
  for (std::size_t i = 0; i + 441 < f.size(); i += 441) loudest = std::max(loudest, rms(f, i, i + 441));
  EXPECT_GT(20 * std::log10(loudest / rms(f, 0, 11025)), 30);
  const int peak = *std::max_element(pcm.begin(), pcm.end(), [](int a, int b) { return std::abs(a) < std::abs(b); });
  std::printf("drop: peak %.1f dBFS, loudest 10 ms %.1f dBFS, room %.1f dBFS\n", 20 * std::log10(std::abs(peak) / 32767.0),
              20 * std::log10(loudest / 32767.0), 20 * std::log10(rms(f, 0, 11025) / 32767.0));
  EXPECT_THROW(read_wav_pcm16((dir / "missing.wav").string()), std::runtime_error);
  EXPECT_THROW(write_wav_pcm16((dir / "no_dir" / "x.wav").string(), pcm), std::runtime_error);
}

}  // namespace
}  // namespace grounded::sim
