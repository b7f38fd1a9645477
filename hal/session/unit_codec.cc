#include "hal/session/unit_codec.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <type_traits>

namespace grounded::hal {
namespace {

constexpr std::uint64_t kMagic = 0x31544E5555524724ull;  // "$GRUUNT1": catches a reader out of step

class Writer {
 public:
  Writer(int fd, SharedFrames* shared) : fd_(fd), shared_(shared) { buf_.reserve(kBuffer); }

  template <typename T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes(&v, sizeof v);
  }
  void bytes(const void* p, std::size_t n) {
    if (n >= kBuffer) {  // an image: straight to the pipe, no copy
      flush();
      raw(p, n);
      return;
    }
    if (buf_.size() + n > kBuffer) flush();
    const auto* c = static_cast<const char*>(p);
    buf_.insert(buf_.end(), c, c + n);
  }
  void str(const std::string& s) {
    put<std::uint64_t>(s.size());
    bytes(s.data(), s.size());
  }
  template <typename T>
  void vec(const std::vector<T>& v) {
    put<std::uint64_t>(v.size());
    bytes(v.data(), v.size() * sizeof(T));
  }
  void vecxd(const Eigen::VectorXd& v) {
    put<std::uint64_t>(std::uint64_t(v.size()));
    bytes(v.data(), std::size_t(v.size()) * sizeof(double));
  }
  // An image goes into a shared slot where one is free (the record names the slot), else through
  // the pipe (slot -1, then the bytes). Small ones always go through the pipe.
  void mat(const cv::Mat& m) {
    const long slot = shared_ && m.total() * m.elemSize() >= kBuffer ? shared_->put(m) : -1;
    put<std::int32_t>(m.rows);
    put<std::int32_t>(m.cols);
    put<std::int32_t>(m.type());
    put<std::int64_t>(slot);
    if (slot >= 0) return;
    const cv::Mat c = m.isContinuous() ? m : m.clone();
    bytes(c.data, c.total() * c.elemSize());
  }
  void flush() {
    raw(buf_.data(), buf_.size());
    buf_.clear();
  }

 private:
  static constexpr std::size_t kBuffer = 1 << 16;
  void raw(const void* p, std::size_t n) {
    const auto* c = static_cast<const char*>(p);
    while (n > 0) {
      const ssize_t w = ::write(fd_, c, n);
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) throw std::runtime_error(std::string("writing a trial's recording to the session: ") + std::strerror(errno));
      c += w;
      n -= std::size_t(w);
    }
  }
  int fd_;
  SharedFrames* shared_;
  std::vector<char> buf_;
};

class Reader {
 public:
  Reader(int fd, sim::FramePool& frames, SharedFrames* shared) : fd_(fd), frames_(frames), shared_(shared) {}
  // False at end of file before the first byte.
  bool first(void* p, std::size_t n) { return fill(p, n, true); }
  template <typename T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    bytes(&v, sizeof v);
    return v;
  }
  void bytes(void* p, std::size_t n) { fill(p, n, false); }
  std::uint64_t count(std::size_t element) {
    const auto n = get<std::uint64_t>();
    if (element > 0 && n > (std::uint64_t(1) << 40) / element) malformed("a length of " + std::to_string(n));
    return n;
  }
  std::string str() {
    std::string s(count(1), '\0');
    bytes(s.data(), s.size());
    return s;
  }
  template <typename T>
  std::vector<T> vec() {
    std::vector<T> v(count(sizeof(T)));
    bytes(v.data(), v.size() * sizeof(T));
    return v;
  }
  Eigen::VectorXd vecxd() {
    Eigen::VectorXd v(Eigen::Index(count(sizeof(double))));
    bytes(v.data(), std::size_t(v.size()) * sizeof(double));
    return v;
  }
  cv::Mat mat() {
    const auto rows = get<std::int32_t>(), cols = get<std::int32_t>(), type = get<std::int32_t>();
    if (rows < 0 || cols < 0 || rows > 1 << 16 || cols > 1 << 16) malformed("an image of " + std::to_string(rows) + "x" + std::to_string(cols));
    if (const auto slot = get<std::int64_t>(); slot >= 0) {
      if (!shared_) malformed("an image in shared memory, where there is none");
      try {
        return shared_->take(long(slot), rows, cols, type);
      } catch (const std::runtime_error& e) {
        malformed(e.what());
      }
    }
    cv::Mat m = frames_.make(rows, cols, type);
    bytes(m.data, m.total() * m.elemSize());
    return m;
  }
  [[noreturn]] static void malformed(const std::string& what) {
    throw std::runtime_error("a session worker's recording is malformed (" + what + ")");
  }

 private:
  bool fill(void* p, std::size_t n, bool at_start) {
    auto* c = static_cast<char*>(p);
    std::size_t got = 0;
    while (got < n) {
      const ssize_t r = ::read(fd_, c + got, n - got);
      if (r < 0 && errno == EINTR) continue;
      if (r < 0) throw std::runtime_error(std::string("reading a session worker's recording: ") + std::strerror(errno));
      if (r == 0) {
        if (at_start && got == 0) return false;
        throw UnitRecordCutShort("a session worker's recording ended part-way (the worker died)");
      }
      got += std::size_t(r);
    }
    return true;
  }
  int fd_;
  sim::FramePool& frames_;
  SharedFrames* shared_;
};

void put_pose(Writer& w, const Eigen::Isometry3d& p) { w.bytes(p.matrix().data(), 16 * sizeof(double)); }
Eigen::Isometry3d get_pose(Reader& r) {
  Eigen::Isometry3d p;
  r.bytes(p.matrix().data(), 16 * sizeof(double));
  return p;
}

void put_interaction(Writer& w, const RecordedInteraction& x) {
  w.str(x.object), w.str(x.block), w.str(x.behaviour);
  w.put(x.trial), w.put(x.attempt), w.put(x.seed), w.put(x.grasp_assist_engaged), w.put(x.start_ns), w.put(x.end_ns);
  w.put<std::uint64_t>(x.rgbd.size());
  for (const auto& f : x.rgbd) w.put(f.time_ns), w.put(f.index), w.mat(f.colour), w.mat(f.depth);
  w.put<std::uint64_t>(x.camera.size());
  for (const auto& f : x.camera) w.put(f.time_ns), w.put(f.index), w.mat(f.image);
  w.put(x.audio.time_ns), w.put(x.audio.first_index), w.put(x.audio.sample_rate), w.vec(x.audio.samples);
  w.put<std::uint64_t>(x.proprio.size());
  for (const auto& s : x.proprio) w.put(s.time_ns), w.vecxd(s.q), w.vecxd(s.dq), w.vecxd(s.tau), w.vecxd(s.hand);
  w.put<std::uint64_t>(x.colours.size());
  for (const auto& [k, c] : x.colours) w.str(k), w.put(c);
  const InteractionTruth& t = x.truth;
  w.str(t.label), w.put(t.known), w.put(t.block_inside), w.put(t.block_off_table);
  put_pose(w, t.object_pose);
  w.bytes(t.block_position.data(), 3 * sizeof(double));
}

RecordedInteraction get_interaction(Reader& r) {
  RecordedInteraction x;
  x.object = r.str(), x.block = r.str(), x.behaviour = r.str();
  x.trial = r.get<std::int64_t>(), x.attempt = r.get<int>(), x.seed = r.get<std::uint64_t>();
  x.grasp_assist_engaged = r.get<bool>(), x.start_ns = r.get<std::int64_t>(), x.end_ns = r.get<std::int64_t>();
  x.rgbd.resize(r.count(1));
  for (auto& f : x.rgbd) f.time_ns = r.get<std::int64_t>(), f.index = r.get<std::uint64_t>(), f.colour = r.mat(), f.depth = r.mat();
  x.camera.resize(r.count(1));
  for (auto& f : x.camera) f.time_ns = r.get<std::int64_t>(), f.index = r.get<std::uint64_t>(), f.image = r.mat();
  x.audio.time_ns = r.get<std::int64_t>(), x.audio.first_index = r.get<std::int64_t>(), x.audio.sample_rate = r.get<int>();
  x.audio.samples = r.vec<std::int16_t>();
  x.proprio.resize(r.count(1));
  for (auto& s : x.proprio) s.time_ns = r.get<std::int64_t>(), s.q = r.vecxd(), s.dq = r.vecxd(), s.tau = r.vecxd(), s.hand = r.vecxd();
  const auto colours = r.count(1);
  for (std::uint64_t i = 0; i < colours; ++i) {
    std::string k = r.str();
    x.colours[k] = r.get<ColourRange>();
  }
  InteractionTruth& t = x.truth;
  t.label = r.str(), t.known = r.get<bool>(), t.block_inside = r.get<bool>(), t.block_off_table = r.get<bool>();
  t.object_pose = get_pose(r);
  r.bytes(t.block_position.data(), 3 * sizeof(double));
  return x;
}

void put_event(Writer& w, const RobotEvent& e) {
  w.put(e.kind), w.put(e.time_ns), w.str(e.object), w.str(e.block), w.str(e.behaviour), w.put(e.trial), w.put(e.attempt);
  w.str(e.text), w.vec(e.args), w.vec(e.answer);
}

RobotEvent get_event(Reader& r) {
  RobotEvent e;
  e.kind = r.get<RobotEventKind>();
  if (std::uint8_t(e.kind) >= kRobotEventKinds) Reader::malformed("a robot event of kind " + std::to_string(int(e.kind)));
  e.time_ns = r.get<std::int64_t>(), e.object = r.str(), e.block = r.str(), e.behaviour = r.str();
  e.trial = r.get<std::int64_t>(), e.attempt = r.get<int>();
  e.text = r.str(), e.args = r.vec<double>(), e.answer = r.vec<double>();
  return e;
}

}  // namespace

void write_unit(int fd, const UnitResult& u, SharedFrames* shared) {
  Writer w(fd, shared);
  w.put(kMagic);
  w.put<std::uint64_t>(u.interactions.size());
  for (const auto& x : u.interactions) put_interaction(w, x);
  w.put<std::uint64_t>(u.events.size());
  for (const auto& e : u.events) put_event(w, e);
  w.put(u.end_ns), w.put(u.sim_seconds), w.put(u.failed_attempts), w.str(u.skipped);
  w.put(u.error), w.str(u.error_message);
  w.flush();
}

bool read_unit(int fd, UnitResult& u, sim::FramePool& frames, SharedFrames* shared) {
  Reader r(fd, frames, shared);
  std::uint64_t magic = 0;
  if (!r.first(&magic, sizeof magic)) return false;
  if (magic != kMagic) Reader::malformed("no record header");
  u = UnitResult{};
  u.interactions.resize(r.count(1));
  for (auto& x : u.interactions) x = get_interaction(r);
  u.events.resize(r.count(1));
  for (auto& e : u.events) e = get_event(r);
  u.end_ns = r.get<std::int64_t>(), u.sim_seconds = r.get<double>(), u.failed_attempts = r.get<int>();
  u.skipped = r.str();
  u.error = r.get<UnitResult::Error>();
  if (std::uint8_t(u.error) > std::uint8_t(UnitResult::Error::Runtime)) Reader::malformed("an error kind");
  u.error_message = r.str();
  return true;
}

}  // namespace grounded::hal
