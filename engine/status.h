// Errors as values. Every fallible engine call returns Status or Expected<T>;
// an Error carries the message and, when it comes from a file, where in it.
// Nothing here throws; callers must look at the result (the types are
// [[nodiscard]]).
#pragma once

#include <cassert>
#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace grounded {

// A position in a text file; line and column are 1-based, 0 = unknown.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;

  bool known() const { return !file.empty(); }
  // "FILE:LINE:COL" (or as much of it as is known).
  std::string to_string() const;
};

class Error {
 public:
  Error() = default;
  explicit Error(std::string message, SourceLocation where = {})
      : message_(std::move(message)), where_(std::move(where)) {}

  const std::string& message() const { return message_; }
  const SourceLocation& where() const { return where_; }
  // "FILE:LINE:COL: error: MESSAGE", or "error: MESSAGE" without a location.
  std::string to_string() const;

 private:
  std::string message_;
  SourceLocation where_;
};

class [[nodiscard]] Status {
 public:
  Status() = default;  // success
  Status(Error error) : error_(std::move(error)) {}  // NOLINT: implicit by design
  static Status ok() { return {}; }

  bool is_ok() const { return !error_.has_value(); }
  explicit operator bool() const { return is_ok(); }
  const Error& error() const {
    assert(error_);
    return *error_;
  }

 private:
  std::optional<Error> error_;
};

template <class T>
class [[nodiscard]] Expected {
 public:
  Expected(T value) : value_(std::move(value)) {}      // NOLINT: implicit by design
  Expected(Error error) : value_(std::move(error)) {}  // NOLINT: implicit by design

  bool is_ok() const { return std::holds_alternative<T>(value_); }
  explicit operator bool() const { return is_ok(); }
  T& value() & {
    assert(is_ok());
    return std::get<T>(value_);
  }
  const T& value() const& {
    assert(is_ok());
    return std::get<T>(value_);
  }
  T&& value() && {
    assert(is_ok());
    return std::get<T>(std::move(value_));
  }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  const Error& error() const {
    assert(!is_ok());
    return std::get<Error>(value_);
  }
  Status status() const { return is_ok() ? Status() : Status(error()); }

 private:
  std::variant<T, Error> value_;
};

}  // namespace grounded

// Propagate a failed Status / Expected from the enclosing function.
#define GROUNDED_RETURN_IF_ERROR(expr)                   \
  do {                                                   \
    auto grounded_status_ = (expr);                      \
    if (!grounded_status_) return grounded_status_.error(); \
  } while (0)
