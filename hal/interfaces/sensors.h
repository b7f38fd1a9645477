// The robot's sensors as the behaviours and (later) the graph sources see them (issue 6):
// RgbdCamera, Camera, Microphone, Proprioception. Each is a timestamped buffer that the binding
// fills as the Robot's clock advances and the caller drains; drain() returns what arrived since the
// last drain, oldest first, and empties the buffer. A buffer keeps at most `capacity` items (the
// oldest are dropped and counted in dropped()), so an undrained sensor cannot exhaust memory.
// Timestamps are int64 ns on the session clock (simulated time in the sim binding). Images are
// cv::Mat owned by the sample (deep copies are the caller's choice). Not thread-safe.
#pragma once
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <opencv2/core.hpp>
#include <vector>

namespace grounded::hal {

template <typename T>
class SampleBuffer {
 public:
  explicit SampleBuffer(std::size_t capacity) : capacity_(capacity == 0 ? 1 : capacity) {}
  void push(T item) {
    if (items_.size() == capacity_) {
      items_.pop_front();
      ++dropped_;
    }
    items_.push_back(std::move(item));
  }
  std::vector<T> drain() {
    std::vector<T> out(std::make_move_iterator(items_.begin()), std::make_move_iterator(items_.end()));
    items_.clear();
    return out;
  }
  std::size_t size() const { return items_.size(); }
  std::uint64_t dropped() const { return dropped_; }

 private:
  std::size_t capacity_;
  std::deque<T> items_;
  std::uint64_t dropped_ = 0;
};

struct RgbdSample {
  std::int64_t time_ns = 0;
  std::uint64_t index = 0;  // frame number of the stream
  cv::Mat colour;           // CV_8UC3 BGR
  cv::Mat depth;            // CV_32F metres, 0 = missing
};

struct ImageSample {
  std::int64_t time_ns = 0;
  std::uint64_t index = 0;
  cv::Mat image;  // CV_8UC3 BGR
};

// A run of consecutive samples; sample k of the block is at time_ns + k * 1e9 / sample_rate.
struct AudioBlock {
  std::int64_t time_ns = 0;
  std::int64_t first_index = 0;  // index of samples[0] in the whole stream
  int sample_rate = 44100;
  std::vector<std::int16_t> samples;
};

struct ProprioSample {
  std::int64_t time_ns = 0;
  Eigen::VectorXd q, dq, tau;  // arm joints: rad, rad/s, N*m
  Eigen::VectorXd hand;        // finger joints (rad), the binding's order
};

// rate_hz: the stream's nominal rate (frames per second, samples per second for audio, samples
// per second for proprioception).
template <typename T>
class Sensor {
 public:
  explicit Sensor(double rate_hz) : rate_hz_(rate_hz) {}
  virtual ~Sensor() = default;
  virtual std::vector<T> drain() = 0;
  virtual std::uint64_t dropped() const = 0;
  double rate_hz() const { return rate_hz_; }

 private:
  double rate_hz_;
};

class RgbdCamera : public Sensor<RgbdSample> {
 public:
  using Sensor::Sensor;
};
class Camera : public Sensor<ImageSample> {
 public:
  using Sensor::Sensor;
};
class Microphone : public Sensor<AudioBlock> {
 public:
  using Sensor::Sensor;
};
class Proprioception : public Sensor<ProprioSample> {
 public:
  using Sensor::Sensor;
};

// A Sensor<T> over a SampleBuffer<T>, for bindings: the binding pushes, the caller drains.
template <typename Base, typename T>
class BufferedSensor : public Base {
 public:
  BufferedSensor(std::size_t capacity, double rate_hz) : Base(rate_hz), buffer_(capacity) {}
  std::vector<T> drain() override { return buffer_.drain(); }
  std::uint64_t dropped() const override { return buffer_.dropped(); }
  void push(T item) { buffer_.push(std::move(item)); }

 private:
  SampleBuffer<T> buffer_;
};

}  // namespace grounded::hal
