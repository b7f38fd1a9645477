#include "engine/packet.h"

#include <cstdio>
#include <cstdlib>

namespace grounded {

const Metadata& Packet::meta() const {
  static const Metadata kEmpty;
  return meta_ ? *meta_ : kEmpty;
}

void Packet::check_type(std::type_index wanted) const {
  if (!type_ || type_->cpp_type != wanted) {
    std::fprintf(stderr, "grounded: packet holds '%s' but a node read it as another C++ type (%s)\n",
                 type_ ? type_->name.c_str() : "nothing", wanted.name());
    std::abort();
  }
}

}  // namespace grounded
