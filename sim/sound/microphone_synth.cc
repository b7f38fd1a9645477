#include "sim/sound/microphone_synth.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include "sim/render/counter_rng.h"
#include "sim/sound/modal_model.h"

namespace grounded::sim {
namespace {

constexpr std::int64_t kCullBlock = 512;  // modes and voices are culled at multiples of this sample
constexpr std::uint64_t kScrapeStream = 0x736372617065ULL;

[[noreturn]] void fail(const std::string& field, const std::string& what) {
  throw std::invalid_argument(field + ": " + what);
}

void check_finite_non_negative(const std::string& field, double v) {
  if (!std::isfinite(v)) fail(field, "not finite");
  if (v < 0) fail(field, "negative (" + std::to_string(v) + ")");
}

using PairKey = std::pair<int, int>;  // (smaller body id, larger body id)

PairKey pair_of(const ContactEvent& e) { return {std::min(e.body_a, e.body_b), std::max(e.body_a, e.body_b)}; }

// A body's resonators are identified by the body and what it is made of: the same body id with
// another material or size (a new episode's object) gets its own bank.
struct BankKey {
  int body;
  double f0, damping, gain, size;
  int modes;
  auto tie() const { return std::tie(body, f0, damping, gain, size, modes); }
  bool operator<(const BankKey& o) const { return tie() < o.tie(); }
};

struct Bank {
  BankKey key;
  SoundMaterial material;
  std::vector<double> frequency, decay, re, im, rot_re, rot_im;
  std::vector<int> active;  // sounding modes, ascending
};

struct Scrape {
  PairKey pair;
  SplitMix64 rng;
  double lp = 0, low = 0, amp = 0, target = 0, alpha = 0, norm = 0;
  std::int64_t expiry = 0;
};

struct Action {
  enum class Kind { Excite, Scrape } kind;
  double onset_s;  // exact onset at the microphone (propagation delay included)
  // Excite
  BankKey bank{};
  SoundMaterial material{};
  Eigen::Vector3d position{0, 0, 0};
  double amplitude = 0, contact_time = 0;
  // Scrape
  PairKey pair{};
  double target = 0, alpha = 0;
  std::int64_t duration = 0;
};

struct PairHistory {
  double last_time, last_impulse;
};

}  // namespace

struct MicrophoneSynth::State {
  MicrophoneOptions options;
  RoomNoise room;
  MicrophoneStats stats;
  double rate;
  double max_hz;
  std::int64_t pos = 0;             // next sample to render
  std::int64_t ops_done_at = -1;    // the sample whose pre-sample operations ran last
  std::uint64_t sequence = 0;
  std::map<std::pair<std::int64_t, std::uint64_t>, Action> pending;  // (sample, sequence)
  std::vector<Bank> banks;          // creation order = summation order
  std::vector<Scrape> scrapes;      // likewise
  std::map<PairKey, PairHistory> pairs;
  std::vector<double> mix;          // scratch

  explicit State(const MicrophoneOptions& o)
      : options(o), room(o.room, o.sample_rate_hz, o.seed), rate(o.sample_rate_hz),
        max_hz(std::min(o.max_mode_hz, 0.45 * o.sample_rate_hz)) {}

  std::int64_t sample_at_or_after(double t) const {
    return static_cast<std::int64_t>(std::ceil(t * rate - 1e-7));
  }

  void schedule(Action a) {
    std::int64_t n = sample_at_or_after(a.onset_s);
    if (n < pos) {  // already rendered: play it now, undecayed, rather than lose it
      n = pos;
      a.onset_s = static_cast<double>(n) / rate;
      ++stats.late_events;
    }
    pending.emplace(std::make_pair(n, sequence++), std::move(a));
  }

  Bank& bank_for(const Action& a) {
    for (Bank& b : banks)
      if (!(b.key < a.bank) && !(a.bank < b.key)) return b;
    Bank b;
    b.key = a.bank;
    b.material = a.material;
    for (const Mode& m : body_modes(a.material, a.bank.size, a.position, max_hz)) {
      b.frequency.push_back(m.frequency_hz);
      b.decay.push_back(m.decay_per_s);
      const double w = 2 * std::numbers::pi * m.frequency_hz / rate, r = std::exp(-m.decay_per_s / rate);
      b.rot_re.push_back(r * std::cos(w));
      b.rot_im.push_back(r * std::sin(w));
    }
    b.re.assign(b.frequency.size(), 0.0);
    b.im.assign(b.frequency.size(), 0.0);
    banks.push_back(std::move(b));
    return banks.back();
  }

  void apply(const Action& a, std::int64_t sample) {
    const double tau0 = std::max(0.0, static_cast<double>(sample) / rate - a.onset_s);
    if (a.kind == Action::Kind::Excite) {
      Bank& b = bank_for(a);
      const std::vector<Mode> modes = body_modes(a.material, a.bank.size, a.position, max_hz);
      bool added = false;
      for (std::size_t n = 0; n < modes.size() && n < b.frequency.size(); ++n) {
        const double amp = a.amplitude * modes[n].gain * contact_pulse_gain(modes[n].frequency_hz, a.contact_time) *
                           std::exp(-modes[n].decay_per_s * tau0);
        if (amp < options.cull_threshold) continue;
        const double phase = 2 * std::numbers::pi * modes[n].frequency_hz * tau0;
        b.re[n] += amp * std::cos(phase);
        b.im[n] += amp * std::sin(phase);
        const int idx = static_cast<int>(n);
        auto it = std::lower_bound(b.active.begin(), b.active.end(), idx);
        if (it == b.active.end() || *it != idx) b.active.insert(it, idx);
        added = true;
      }
      if (added) ++stats.excitations;
      return;
    }
    auto it = std::find_if(scrapes.begin(), scrapes.end(), [&](const Scrape& s) { return s.pair == a.pair; });
    if (it == scrapes.end()) {
      if (a.target <= 0) return;
      const auto key = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a.pair.first)) << 32) |
                       static_cast<std::uint32_t>(a.pair.second);
      scrapes.push_back(Scrape{a.pair, SplitMix64(stream_key(options.seed, kScrapeStream, key))});
      it = scrapes.end() - 1;
    }
    it->target = a.target;
    it->alpha = a.alpha;
    // Uniform noise through a one-pole low-pass has RMS sqrt(alpha / (2 - alpha) / 3).
    it->norm = 1.0 / std::sqrt(a.alpha / (2 - a.alpha) / 3.0);
    it->expiry = sample + a.duration;
  }

  void cull() {
    const double thr2 = options.cull_threshold * options.cull_threshold;
    for (Bank& b : banks) {
      std::erase_if(b.active, [&](int n) {
        if (b.re[n] * b.re[n] + b.im[n] * b.im[n] >= thr2) return false;
        b.re[n] = b.im[n] = 0;
        return true;
      });
    }
    std::erase_if(banks, [](const Bank& b) { return b.active.empty(); });
    std::erase_if(scrapes, [&](const Scrape& s) { return s.target == 0 && s.amp < 1e-7 && s.expiry <= pos; });
    // Forget pairs that have not touched for a second (they can no longer be "continuing").
    const double now = static_cast<double>(pos) / rate;
    std::erase_if(pairs, [&](const auto& kv) { return kv.second.last_time < now - 1.0; });
  }

  // Operations that happen just before sample `pos` is rendered, once per sample position.
  void pre_sample_ops() {
    if (ops_done_at == pos) return;
    ops_done_at = pos;
    if (pos % kCullBlock == 0) cull();
    while (!pending.empty() && pending.begin()->first.first <= pos) {
      apply(pending.begin()->second, pos);
      pending.erase(pending.begin());
    }
  }

  void render_segment(std::span<double> out) {
    std::fill(out.begin(), out.end(), 0.0);
    const std::size_t len = out.size();
    int sounding = 0;
    for (Bank& b : banks) {
      const std::vector<int>& act = b.active;
      sounding += static_cast<int>(act.size());
      std::size_t k = 0;
      // Four resonators per pass: independent recurrences keep the FPU busy; the sum order is
      // fixed by the active list, so results do not depend on how time is split into segments.
      for (; k + 4 <= act.size(); k += 4) {
        const int i0 = act[k], i1 = act[k + 1], i2 = act[k + 2], i3 = act[k + 3];
        double r0 = b.re[i0], m0 = b.im[i0], r1 = b.re[i1], m1 = b.im[i1];
        double r2 = b.re[i2], m2 = b.im[i2], r3 = b.re[i3], m3 = b.im[i3];
        const double c0 = b.rot_re[i0], s0 = b.rot_im[i0], c1 = b.rot_re[i1], s1 = b.rot_im[i1];
        const double c2 = b.rot_re[i2], s2 = b.rot_im[i2], c3 = b.rot_re[i3], s3 = b.rot_im[i3];
        for (std::size_t n = 0; n < len; ++n) {
          out[n] += (m0 + m1) + (m2 + m3);
          const double t0 = r0 * c0 - m0 * s0, t1 = r1 * c1 - m1 * s1;
          const double t2 = r2 * c2 - m2 * s2, t3 = r3 * c3 - m3 * s3;
          m0 = r0 * s0 + m0 * c0, m1 = r1 * s1 + m1 * c1, m2 = r2 * s2 + m2 * c2, m3 = r3 * s3 + m3 * c3;
          r0 = t0, r1 = t1, r2 = t2, r3 = t3;
        }
        b.re[i0] = r0, b.im[i0] = m0, b.re[i1] = r1, b.im[i1] = m1;
        b.re[i2] = r2, b.im[i2] = m2, b.re[i3] = r3, b.im[i3] = m3;
      }
      for (; k < act.size(); ++k) {
        const int i = act[k];
        double r = b.re[i], m = b.im[i];
        const double c = b.rot_re[i], s = b.rot_im[i];
        for (std::size_t n = 0; n < len; ++n) {
          out[n] += m;
          const double t = r * c - m * s;
          m = r * s + m * c;
          r = t;
        }
        b.re[i] = r, b.im[i] = m;
      }
    }
    stats.mode_samples += static_cast<std::int64_t>(sounding) * static_cast<std::int64_t>(len);
    stats.active_modes = sounding;
    // Scraping: smoothed amplitude (2 ms), one-pole low-pass noise, one-pole high-pass at 80 Hz.
    const double smooth = 1 - std::exp(-1.0 / (0.002 * rate));
    const double high = 1 - std::exp(-2 * std::numbers::pi * 80.0 / rate);
    for (Scrape& s : scrapes) {
      for (std::size_t n = 0; n < len; ++n) {
        if (pos + static_cast<std::int64_t>(n) >= s.expiry) s.target = 0;
        s.amp += smooth * (s.target - s.amp);
        s.lp += s.alpha * (s.rng.uniform_pm1() - s.lp);
        s.low += high * (s.lp - s.low);
        out[n] += s.amp * s.norm * (s.lp - s.low);
      }
    }
    stats.active_scrapes = static_cast<int>(scrapes.size());
    room.add_to(out);
  }

  double limit(double x) {
    const double k = options.limiter_knee, a = std::fabs(x);
    if (a <= k) return x;
    ++stats.limited_samples;
    return std::copysign(k + (1 - k) * std::tanh((a - k) / (1 - k)), x);
  }

  template <typename Sink>
  void render_until(double time_s, Sink&& sink) {
    if (!std::isfinite(time_s)) fail("render_until.time_s", "not finite");
    const std::int64_t end = sample_at_or_after(time_s);
    while (pos < end) {
      pre_sample_ops();
      std::int64_t next = std::min(end, (pos / kCullBlock + 1) * kCullBlock);
      if (!pending.empty()) next = std::min(next, std::max(pos + 1, pending.begin()->first.first));
      mix.resize(static_cast<std::size_t>(next - pos));
      render_segment(mix);
      for (double v : mix) sink(limit(v));
      pos = next;
    }
  }
};

MicrophoneSynth::MicrophoneSynth(const MicrophoneOptions& o) {
  const double rate = o.sample_rate_hz;
  if (!(std::isfinite(rate) && rate >= 8000 && rate <= 384000 && rate == std::floor(rate)))
    fail("microphone.sample_rate_hz", "must be a whole number of Hz in 8000..384000");
  if (!o.position_world.allFinite()) fail("microphone.position_world", "not finite");
  if (!(std::isfinite(o.step_s) && o.step_s > 0 && o.step_s < 1)) fail("microphone.step_s", "must be in (0, 1) s");
  check_finite_non_negative("microphone.impulse_gain", o.impulse_gain);
  check_finite_non_negative("microphone.scrape_gain", o.scrape_gain);
  check_finite_non_negative("microphone.min_excitation_ns", o.min_excitation_ns);
  check_finite_non_negative("microphone.speed_of_sound", o.speed_of_sound);
  if (!(std::isfinite(o.min_distance_m) && o.min_distance_m > 0)) fail("microphone.min_distance_m", "must be > 0");
  if (!(std::isfinite(o.cull_threshold) && o.cull_threshold > 0)) fail("microphone.cull_threshold", "must be > 0");
  if (!(o.max_mode_hz > 0)) fail("microphone.max_mode_hz", "must be > 0");
  if (!(o.limiter_knee > 0 && o.limiter_knee < 1)) fail("microphone.limiter_knee", "must be in (0, 1)");
  state_ = std::make_unique<State>(o);
}

MicrophoneSynth::~MicrophoneSynth() = default;
MicrophoneSynth::MicrophoneSynth(MicrophoneSynth&&) noexcept = default;
MicrophoneSynth& MicrophoneSynth::operator=(MicrophoneSynth&&) noexcept = default;

void MicrophoneSynth::push(std::span<const ContactEvent> events) {
  State& s = *state_;
  const MicrophoneOptions& o = s.options;
  for (std::size_t i = 0; i < events.size(); ++i) {
    const ContactEvent& e = events[i];
    const std::string f = "events[" + std::to_string(i) + "]";
    check_finite_non_negative(f + ".time_s", e.time_s);
    check_finite_non_negative(f + ".normal_impulse", e.normal_impulse);
    check_finite_non_negative(f + ".sliding_speed", e.sliding_speed);
    check_finite_non_negative(f + ".size_a_m", e.size_a_m);
    check_finite_non_negative(f + ".size_b_m", e.size_b_m);
    if (!e.position_world.allFinite()) fail(f + ".position_world", "not finite");
    validate_material(e.material_a, (f + ".material_a").c_str());
    validate_material(e.material_b, (f + ".material_b").c_str());
  }
  s.stats.events += static_cast<std::int64_t>(events.size());

  // Group the events of one pair that fall within one step (several contact points, or one
  // contact reported twice): impulses add, the earliest time and the largest speed count.
  std::vector<std::size_t> order(events.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const PairKey pa = pair_of(events[a]), pb = pair_of(events[b]);
    return pa != pb ? pa < pb : events[a].time_s < events[b].time_s;
  });
  struct Group {
    std::size_t first;
    double time, impulse, speed;
    Eigen::Vector3d weighted_position;
  };
  std::vector<Group> groups;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const ContactEvent& e = events[order[k]];
    if (!groups.empty()) {
      Group& g = groups.back();
      const ContactEvent& head = events[g.first];
      if (pair_of(head) == pair_of(e) && e.time_s < g.time + 0.999 * o.step_s) {
        g.impulse += e.normal_impulse;
        g.speed = std::max(g.speed, e.sliding_speed);
        g.weighted_position += e.normal_impulse * e.position_world;
        continue;
      }
    }
    groups.push_back({order[k], e.time_s, e.normal_impulse, e.sliding_speed, e.normal_impulse * e.position_world});
  }
  std::stable_sort(groups.begin(), groups.end(), [](const Group& a, const Group& b) { return a.time < b.time; });

  for (const Group& g : groups) {
    const ContactEvent& e = events[g.first];
    const Eigen::Vector3d where = g.impulse > 0 ? Eigen::Vector3d(g.weighted_position / g.impulse) : e.position_world;
    const PairKey pair = pair_of(e);
    auto [it, fresh] = s.pairs.try_emplace(pair, PairHistory{g.time, 0.0});
    const bool continuing = !fresh && g.time - it->second.last_time <= 1.5 * o.step_s && g.time >= it->second.last_time;
    const double new_impulse = g.impulse - (continuing ? it->second.last_impulse : 0.0);
    it->second = {g.time, g.impulse};

    const double r = std::max(o.min_distance_m, (where - o.position_world).norm());
    const double onset = g.time + (o.speed_of_sound > 0 ? r / o.speed_of_sound : 0.0);
    if (new_impulse > o.min_excitation_ns) {
      const double tau = std::max(contact_time_s(e.material_a), contact_time_s(e.material_b));
      const std::pair<const SoundMaterial*, double> bodies[2] = {{&e.material_a, e.size_a_m}, {&e.material_b, e.size_b_m}};
      const int ids[2] = {e.body_a, e.body_b};
      for (int side = 0; side < 2; ++side) {
        const SoundMaterial& m = *bodies[side].first;
        if (m.modes == 0 || m.gain == 0) continue;
        Action a{Action::Kind::Excite, onset};
        a.bank = {ids[side], m.f0_hz, m.damping, m.gain, bodies[side].second, m.modes};
        a.material = m;
        a.position = where;
        a.amplitude = o.impulse_gain * new_impulse / r;
        a.contact_time = tau;
        s.schedule(std::move(a));
      }
    }
    if (g.speed > 0 && g.impulse > 0 && o.scrape_gain > 0) {
      const double force = g.impulse / o.step_s;
      const double gains = 0.5 * ((e.material_a.modes ? e.material_a.gain : 0) + (e.material_b.modes ? e.material_b.gain : 0));
      const double tau = std::max(contact_time_s(e.material_a), contact_time_s(e.material_b));
      const double cutoff = std::min(0.4 * s.rate, (300.0 + 6000.0 * g.speed) / (1.0 + 1000.0 * tau));
      Action a{Action::Kind::Scrape, onset};
      a.pair = pair;
      a.target = std::min(0.5, o.scrape_gain * force * g.speed * gains / r);
      a.alpha = 1 - std::exp(-2 * std::numbers::pi * cutoff / s.rate);
      a.duration = static_cast<std::int64_t>(std::ceil(1.5 * o.step_s * s.rate));
      s.schedule(std::move(a));
    }
  }
}

void MicrophoneSynth::render_until(double time_s, std::vector<std::int16_t>& out) {
  state_->render_until(time_s, [&out](double v) {
    out.push_back(static_cast<std::int16_t>(std::clamp<long>(std::lround(v * 32767.0), -32768, 32767)));
  });
}

void MicrophoneSynth::render_until(double time_s, std::vector<float>& out) {
  state_->render_until(time_s, [&out](double v) { out.push_back(static_cast<float>(v)); });
}

void MicrophoneSynth::set_microphone_position(const Eigen::Vector3d& p) {
  if (!p.allFinite()) fail("microphone.position_world", "not finite");
  state_->options.position_world = p;
}

std::int64_t MicrophoneSynth::samples_rendered() const { return state_->pos; }
const MicrophoneStats& MicrophoneSynth::stats() const { return state_->stats; }
const MicrophoneOptions& MicrophoneSynth::options() const { return state_->options; }

}  // namespace grounded::sim
