#include "hal/session/shared_frames.h"

#include <sys/mman.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

namespace grounded::hal {
namespace {

// A slot is free, holds a frame put() wrote that the session has not taken, or is the session's.
constexpr std::uint32_t kFree = 0, kForSession = 1, kSessions = 2;
static_assert(std::atomic<std::uint32_t>::is_always_lock_free, "slot states are shared between processes");

std::size_t page_rounded(std::size_t n) {
  const auto page = std::size_t(::sysconf(_SC_PAGESIZE));
  return (n + page - 1) / page * page;
}

}  // namespace

// The mapping: a page-rounded table of slot states, then each class's slots in turn. As the
// frames' allocator it frees a slot when OpenCV releases the last Mat of it.
class SharedFrames::Memory : public cv::MatAllocator {
 public:
  struct Class {
    std::size_t slot_bytes, slots, first, offset;  // first: the number of its first slot
  };

  explicit Memory(const std::vector<SizeClass>& classes) {
    std::size_t slots = 0;
    for (const SizeClass& c : classes) {
      if (c.slots == 0 || c.slot_bytes == 0) throw std::invalid_argument("shared frames: a size class of no slots or no bytes");
      slots += c.slots;
    }
    std::size_t offset = page_rounded(slots * sizeof(std::atomic<std::uint32_t>));
    std::size_t first = 0;
    for (const SizeClass& c : classes) {
      const std::size_t bytes = page_rounded(c.slot_bytes);
      classes_.push_back({bytes, c.slots, first, offset});
      first += c.slots;
      offset += bytes * c.slots;
    }
    bytes_ = offset;
    void* p = ::mmap(nullptr, bytes_, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    if (p == MAP_FAILED)
      throw std::runtime_error("shared frames: cannot map " + std::to_string(bytes_ >> 20) + " MiB: " + std::strerror(errno));
    base_ = static_cast<unsigned char*>(p);
    states_ = reinterpret_cast<std::atomic<std::uint32_t>*>(base_);  // zero pages: every slot free
    mapped_.assign(slots, false);
  }

  ~Memory() override { ::munmap(base_, bytes_); }

  const std::vector<Class>& classes() const { return classes_; }
  std::size_t slots() const { return mapped_.size(); }
  std::atomic<std::uint32_t>& state(std::size_t slot) const { return states_[slot]; }

  // Maps a slot's pages into this process in one call the first time it is used here, where a
  // page-by-page first touch would trap once per page (on a virtualised machine that costs more
  // than the copy). Each process keeps its own record: the fork gives the worker a copy of the
  // session's, made before either used a slot.
  void map_in(const Class& c, std::size_t slot, bool for_writing) {
    if (mapped_[slot]) return;
    mapped_[slot] = true;
    (void)::madvise(address(c, slot), c.slot_bytes, for_writing ? MADV_POPULATE_WRITE : MADV_POPULATE_READ);
  }
  unsigned char* address(const Class& c, std::size_t slot) const { return base_ + c.offset + (slot - c.first) * c.slot_bytes; }
  const Class* class_of(std::size_t slot) const {
    for (const Class& c : classes_)
      if (slot >= c.first && slot < c.first + c.slots) return &c;
    return nullptr;
  }

  // A Mat of the session's over `slot`, which this allocator frees.
  cv::Mat wrap(std::size_t slot, unsigned char* data, int rows, int cols, int type) {
    cv::Mat m(rows, cols, type, data);
    auto* u = new cv::UMatData(this);
    u->data = u->origdata = data;
    u->size = m.total() * m.elemSize();
    u->userdata = reinterpret_cast<void*>(slot);
    u->refcount = 1;
    m.u = u;  // the Mat now counts references to the slot and releases it through deallocate()
    refs_.fetch_add(1, std::memory_order_relaxed);
    return m;
  }

  cv::UMatData* allocate(int, const int*, int, void*, std::size_t*, cv::AccessFlag, cv::UMatUsageFlags) const override {
    return nullptr;  // never asked: frames are made by wrap(), and copies use OpenCV's allocator
  }
  bool allocate(cv::UMatData* u, cv::AccessFlag, cv::UMatUsageFlags) const override { return u != nullptr; }

  void deallocate(cv::UMatData* u) const override {
    if (!u) return;
    const auto slot = reinterpret_cast<std::size_t>(u->userdata);
    delete u;
    states_[slot].store(kFree, std::memory_order_release);  // after every read of the session's
    const_cast<Memory*>(this)->unref();
  }

  // One reference for the SharedFrames, one for each frame taken: the last to go unmaps.
  void unref() {
    if (refs_.fetch_sub(1, std::memory_order_acq_rel) == 1) delete this;
  }

 private:
  std::vector<Class> classes_;
  unsigned char* base_ = nullptr;
  std::size_t bytes_ = 0;
  std::atomic<std::uint32_t>* states_ = nullptr;
  std::atomic<std::size_t> refs_{1};
  std::vector<bool> mapped_;  // per slot, whether this process has mapped it in
};

SharedFrames::SharedFrames(const std::vector<SizeClass>& classes)
    : memory_(new Memory(classes)) {}

SharedFrames::~SharedFrames() { memory_->unref(); }

long SharedFrames::put(const cv::Mat& m) {
  const std::size_t row_bytes = std::size_t(m.cols) * m.elemSize(), bytes = row_bytes * std::size_t(m.rows);
  const auto& classes = memory_->classes();
  for (const Memory::Class& c : classes) {
    if (bytes > c.slot_bytes) continue;  // classes need not be sorted: any that fits, in order
    // First fit: the lowest free slot, so the pages in use are as few as the frames in flight
    // (a page's first write costs more than a frame's copy) and stay mapped in both processes.
    for (std::size_t slot = c.first; slot < c.first + c.slots; ++slot) {
      if (memory_->state(slot).load(std::memory_order_acquire) != kFree) continue;
      memory_->map_in(c, slot, true);
      unsigned char* to = memory_->address(c, slot);
      if (m.isContinuous()) {
        std::memcpy(to, m.data, bytes);
      } else {
        for (int r = 0; r < m.rows; ++r) std::memcpy(to + std::size_t(r) * row_bytes, m.ptr(r), row_bytes);
      }
      // The session learns of the slot through the pipe, after this; the store only marks it
      // taken for the worker's own next search.
      memory_->state(slot).store(kForSession, std::memory_order_relaxed);
      return long(slot);
    }
  }
  return -1;
}

cv::Mat SharedFrames::take(long slot, int rows, int cols, int type) {
  const Memory::Class* c = slot < 0 ? nullptr : memory_->class_of(std::size_t(slot));
  if (!c) throw std::runtime_error("shared frames: no slot " + std::to_string(slot));
  if (rows < 0 || cols < 0 || std::size_t(rows) * std::size_t(cols) * CV_ELEM_SIZE(type) > c->slot_bytes)
    throw std::runtime_error("shared frames: a " + std::to_string(rows) + "x" + std::to_string(cols) +
                             " image does not fit slot " + std::to_string(slot));
  std::uint32_t expected = kForSession;  // taken once: a second take of it is an error, not a second owner
  if (!memory_->state(std::size_t(slot)).compare_exchange_strong(expected, kSessions, std::memory_order_acquire))
    throw std::runtime_error("shared frames: slot " + std::to_string(slot) + " holds no frame");
  memory_->map_in(*c, std::size_t(slot), false);
  return memory_->wrap(std::size_t(slot), memory_->address(*c, std::size_t(slot)), rows, cols, type);
}

std::size_t SharedFrames::slots() const { return memory_->slots(); }

std::size_t SharedFrames::free_slots() const {
  std::size_t n = 0;
  for (std::size_t s = 0; s < memory_->slots(); ++s) n += memory_->state(s).load(std::memory_order_acquire) == kFree;
  return n;
}

}  // namespace grounded::hal
