// The head microphone of the simulation (thesis chapter 3: 44.1 kHz, 16-bit, mono): contact
// events from the physics in, audio samples out (issue 5, "Sensors").
//
// Model (van den Doel, Kry, Pai 2001, "FoleyAutomatic"; modal_model.h for the modes):
//   - impacts: each event's new impulse excites the modal resonators of both bodies, summed per
//     body, onset placed at its exact time inside the step (sub-sample: the resonator state is
//     advanced to the first sample after the onset);
//   - sustained contact: events of a pair in consecutive steps excite only the increase of the
//     impulse over the pair's previous step, so resting contact is silent and a block rattling in
//     a container is loud;
//   - scraping/rolling: band-limited noise per touching pair, amplitude ~ normal force * sliding
//     speed, brighter when faster, darker for soft materials;
//   - room noise (room_noise.h); distance attenuation 1/r from the contact to the microphone
//     (clamped below min_distance_m) and propagation delay r / speed_of_sound;
//   - output scaled to full scale 1.0, soft-limited above limiter_knee, then 16-bit PCM.
// Departures from FoleyAutomatic: no surface-profile model (scraping is filtered noise that does
// not drive the resonators), no per-object measured modes, no room reverberation.
//
// Streaming: call push() with the events of each physics step (or several steps), then
// render_until(t) to get every sample with time n / fs < t. An event whose onset sample was
// already rendered is played, as if it started there, at the first unrendered sample (counted in
// stats().late_events).
// Cost: proportional to the number of sounding modes and pairs; modes whose amplitude falls
// below cull_threshold are dropped every 512 samples.
// Determinism: output depends only on the options, the seed and the pushed events; it is
// bit-identical however render_until calls split the time, as long as each event is pushed
// before the samples at its onset are rendered. Not thread-safe (one synth per microphone).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "sim/sound/contact_event.h"
#include "sim/sound/room_noise.h"

namespace grounded::sim {

struct MicrophoneOptions {
  double sample_rate_hz = 44100;                  // whole Hz
  Eigen::Vector3d position_world{0.05, 0, 1.5};   // in the robot's head (sim/world may move it)
  double step_s = 0.001;            // physics step: events of one pair closer than this are one contact
  double impulse_gain = 6.0;        // modal amplitude (full scale) per N*s of new impulse, at 1 m, material gain 1
  double scrape_gain = 0.1;         // noise RMS (full scale) per W of friction power (N * m/s), at 1 m
  double min_excitation_ns = 1e-5;  // N*s: smaller impulse increases are ignored (solver jitter)
  double min_distance_m = 0.1;      // 1/r attenuation is clamped below this distance
  double speed_of_sound = 343;      // m/s; 0 = no propagation delay
  double cull_threshold = 1e-6;     // modes below this amplitude (full scale) stop being synthesised
  double max_mode_hz = 16000;       // no modes above (and never above 0.45 sample_rate_hz)
  double limiter_knee = 0.9;        // |x| above this is soft-limited towards 1.0 (tanh)
  RoomNoiseOptions room;
  std::uint64_t seed = 0;           // drives the room and scraping noise only
};

struct MicrophoneStats {
  std::int64_t events = 0;         // events pushed
  std::int64_t excitations = 0;    // body excitations applied
  std::int64_t late_events = 0;    // events whose onset was already rendered
  std::int64_t limited_samples = 0;  // samples above limiter_knee
  std::int64_t mode_samples = 0;   // sum over samples of sounding modes (the cost)
  int active_modes = 0;            // modes sounding now
  int active_scrapes = 0;          // scraping voices sounding now
};

class MicrophoneSynth {
 public:
  // Throws std::invalid_argument naming the offending option.
  explicit MicrophoneSynth(const MicrophoneOptions& options = {});
  ~MicrophoneSynth();
  MicrophoneSynth(MicrophoneSynth&&) noexcept;
  MicrophoneSynth& operator=(MicrophoneSynth&&) noexcept;

  // Queues contact events. Throws std::invalid_argument naming the event and field (e.g.
  // "events[3].material_a.f0_hz") for NaN, negative impulses or speeds, or bad materials; then no
  // event of the call is queued.
  void push(std::span<const ContactEvent> events);

  // Appends every not yet rendered sample with time n / fs < time_s to `out`.
  void render_until(double time_s, std::vector<std::int16_t>& out);
  // The same before 16-bit conversion: full scale 1.0, after the limiter.
  void render_until(double time_s, std::vector<float>& out);

  void set_microphone_position(const Eigen::Vector3d& position_world);
  std::int64_t samples_rendered() const;
  const MicrophoneStats& stats() const;
  const MicrophoneOptions& options() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace grounded::sim
