// A trial protocol (issue 6): which objects and blocks, how many trials, in which order, which
// behaviours in sequence, and which of them are recorded with which sensors. Data, not code: the
// thesis's chapters ship as graphs/protocols/*.yaml (format in docs/hal.md, "Protocols").
//
// Chapter 4: grasp block, position (uniform 40x40 cm), drop, push (recorded: RGB-D);
// chapter 5: grasp block, position (Gaussian), then six recorded behaviours (audio + RGB-D),
//            round robin over the 20 objects; chapter 6: the whole trial recorded by a colour
//            camera at 15 fps, five blocks per object.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hal/behaviours/drop_points.h"
#include "sim/objects/object_spec.h"

namespace grounded::hal {

enum class SensorKind { Rgbd, Camera, Audio, Proprio };
const char* sensor_kind_name(SensorKind kind);  // "rgbd", "camera", "audio", "proprio"

// One step of a trial. Behaviours: grasp_block, position_above, drop_block, push, reach_object,
// grasp_object, lift_object, move_right, shake, flip, drop_object, wave, look (a still RGB-D frame
// of the scene).
struct ProtocolStep {
  std::string behaviour;
  std::vector<SensorKind> record{};  // empty: run, not recorded
  int line = 0;                    // where it is in the protocol file (0: not from a file)
  bool records(SensorKind k) const;
};

// HSV ranges of a tracked feature in OpenCV units (H 0..179 and wraps when min > max; S, V 0..255):
// the experimenter's knowledge of what colour the block, the hand and each object are.
struct ColourRange {
  int h_min = 0, h_max = 179, s_min = 0, s_max = 255, v_min = 0, v_max = 255;
};

struct DropPointSpec {
  enum class Kind { Ch4, Ch5, Ch6 } kind = Kind::Ch5;
  double sd_per_width = 0.25;  // ch5 only
  // ch4 and ch6 only: the side of the uniform square, metres, instead of the thesis's (0.40 and
  // 0.10): for asking how the drop area decides a chapter's result. 0 = the thesis's.
  double width_m = 0.0;
};

enum class TrialOrder { RoundRobin, ObjectByObject };

// Where a camera is mounted, in the world frame (metres; the robot's base at the origin, x away
// from the robot over the table, z up): the point it is at and the point it looks at, image up
// toward +z. It must not look straight down (the image's up would be undefined).
struct CameraMount {
  Eigen::Vector3d eye{0, 0, 0}, look_at{1, 0, 0};
};

struct Protocol {
  std::string name;
  std::string file;                  // where it was read from ("" if built in code)
  std::string object_set;            // a shipped set name ("ch5") or an object-set file (relative to `file`'s folder)
  std::vector<std::string> objects;  // subset of the set, in this order; empty = all, file order
  std::vector<std::string> blocks{"small_block"};  // every object is tried with every block
  int trials = 100;                  // per object and block
  TrialOrder order = TrialOrder::RoundRobin;
  DropPointSpec drop_points;
  bool grasp_assist = true;          // sim only (WorldConfig.grasp_assist), logged per trial
  int grasp_retries = 3;             // a failed grasp repeats the trial at most this often
  bool replace_block = false;        // ch4: the experimenter puts a block that fell off back
  bool look_first = true;            // a still RGB-D frame of each object before its first trial
  std::vector<ProtocolStep> sequence;
  // Non-empty: the whole trial is one interaction (behaviour "trial") recorded with these
  // sensors, as chapter 6 films it; the steps' own `record` must then be empty.
  std::vector<SensorKind> record_trial;
  std::map<std::string, ColourRange> colours;  // "block", "hand", and per object name (else from its colour)
  // The ZCam's mount; unset: on the robot's head. Chapter 4's one-arm platform had its own
  // (thesis §4.2 gives no placement; ours looks into the containers, graphs/protocols/ch4.yaml).
  // Applied to the simulated bindings a Session makes; a binding given to the Session has its own.
  std::optional<CameraMount> zcam;
  // The protocol's own behaviour options, "behaviour.field=value" (behaviour_params.h), applied
  // over the behaviours' defaults and under a session's own (SessionOptions::behaviour_params).
  std::vector<std::string> behaviour_params;
  int select_line = 0, blocks_line = 0;          // where `select` and `blocks` are (0: not in the file)
  int look_first_line = 0, record_trial_line = 0, zcam_line = 0;  // likewise
};

// "FILE:LINE: field: " of a protocol field ("protocol 'NAME': field: " for one built in code, and
// without the line where it is 0), the prefix of the errors found after loading.
std::string protocol_where(const Protocol& protocol, int line, const std::string& field);

// Whether any step, the whole-trial recording or (Rgbd) look_first's still frame records `kind`.
bool protocol_records(const Protocol& protocol, SensorKind kind);

// Whether a protocol or object-set reference names a file (a path or a .yaml name) rather than
// a shipped one ("ch5").
bool names_a_file(const std::string& reference);

// The object grasp is three steps, so that only the closing of the hand is recorded (thesis ch5:
// the grasp took 1 s): reach_object, grasp_object, lift_object, always together and in this order
// (lift_object tells whether the hand holds the object). Throws std::invalid_argument naming the
// file, the step's line and the step otherwise; load_protocol and Session check it.
void check_grasp_steps(const Protocol& protocol);

// Reads a protocol file. Errors are std::invalid_argument "FILE:LINE: field: reason".
Protocol load_protocol(const std::string& path);
// A shipped protocol by name ("ch4", "ch5", "ch5_novel", ...): graphs/protocols/<name>.yaml.
Protocol load_shipped_protocol(const std::string& name);

// A colour range around a surface's linear RGB albedo (0..1, as the object-set files give it),
// judged as the camera shows it (sRGB): hue +-16 degrees for saturated colours, a band of low
// saturation and the colour's brightness for greys, white and black. `jitter` is how far each
// linear channel of the surface's colour may stray between trials (the experimenter's
// domain randomisation, sim::DomainRandomisation::colour_jitter), which a grey's band of
// saturation takes in.
ColourRange colour_range_for(float r, float g, float b, double jitter);
// The colour a trial's tracker follows for `key` ("block", "hand" or an object's base name): the
// protocol's `colours` entry where it has one, else colour_range_for(rgb, jitter).
ColourRange tracked_colour(const Protocol& protocol, const std::string& key, const Eigen::Vector3f& rgb,
                           double jitter);

// How the camera shows a surface of linear albedo (r, g, b) lit at `light` times full light: its
// sRGB colour in OpenCV's HSV units (H 0..179, S and V 0..255), as the tracker's masks judge it.
struct CameraHsv {
  int h = 0, s = 0, v = 0;
};
CameraHsv camera_hsv(float r, float g, float b, float light = 1.0f);
bool contains(const ColourRange& range, const CameraHsv& colour);

// The experimenter's measure of an object's upper end across the hand's closing direction (the
// world's y: grasp_object closes along -y on the right-hand wall), in metres: the rim of an upright
// object, the base of a flipped one; a round object's diameter, a rectangular one's y side.
double grasp_width(const sim::ObjectSpec& object);

// Where the protocol's position_above draws drop points over `object` (chapter 5's spread is
// proportional to the width of the object's upper edge).
DropPointDistribution drop_points(const DropPointSpec& spec, const sim::ObjectSpec& object);

}  // namespace grounded::hal
