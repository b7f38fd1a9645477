// A packet: an immutable, reference-counted payload stamped with a time on the
// session clock and the metadata of the interaction it belongs to. Copying a
// packet copies two shared pointers and a timestamp, never the payload.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>

#include "engine/metadata.h"
#include "engine/payload_type.h"

namespace grounded {

// Nanoseconds on the session clock: simulated time in the simulation, steady
// time on the robot, the recorded time in a replay.
using Timestamp = int64_t;
inline constexpr Timestamp kTimestampMin = std::numeric_limits<int64_t>::min() / 2;
inline constexpr Timestamp kTimestampMax = std::numeric_limits<int64_t>::max() / 2;

class Packet {
 public:
  Packet() = default;
  Packet(std::shared_ptr<const void> payload, const PayloadType* type, Timestamp ts,
         std::shared_ptr<const Metadata> meta)
      : payload_(std::move(payload)), type_(type), timestamp_(ts), meta_(std::move(meta)) {}

  template <class T>
  static Packet make(T value, Timestamp ts, std::shared_ptr<const Metadata> meta = nullptr) {
    return Packet(std::make_shared<const T>(std::move(value)), &payload_type<T>(), ts, std::move(meta));
  }

  bool empty() const { return payload_ == nullptr; }
  Timestamp timestamp() const { return timestamp_; }
  const PayloadType& type() const { return *type_; }
  const void* raw() const { return payload_.get(); }
  const std::shared_ptr<const void>& shared_payload() const { return payload_; }

  // The metadata; a shared empty record when none was attached.
  const Metadata& meta() const;
  const std::shared_ptr<const Metadata>& shared_meta() const { return meta_; }

  // The payload as T. Aborts if the packet holds another type: ports are
  // type-checked at load, so a mismatch here is a bug in a node.
  template <class T>
  const T& get() const {
    check_type(typeid(T));
    return *static_cast<const T*>(payload_.get());
  }
  template <class T>
  bool holds() const {
    return type_ && type_->cpp_type == typeid(T);
  }

  // Same payload and metadata, another time.
  Packet at(Timestamp ts) const { return Packet(payload_, type_, ts, meta_); }

 private:
  void check_type(std::type_index wanted) const;

  std::shared_ptr<const void> payload_;
  const PayloadType* type_ = nullptr;
  Timestamp timestamp_ = 0;
  std::shared_ptr<const Metadata> meta_;
};

}  // namespace grounded
