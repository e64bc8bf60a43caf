#pragma once
// A value or the reason there is none: what getInput returns, as in BT.CPP.
#include <optional>
#include <string>
#include <utility>

#include "bt_core/errors.hpp"

namespace dronebee::bt {

template <class T>
class Expected {
 public:
  Expected(T value) : value_(std::move(value)) {}  // NOLINT: implicit like BT.CPP's Expected
  static Expected failure(std::string error) { return Expected(std::move(error), 0); }

  explicit operator bool() const { return value_.has_value(); }
  bool has_value() const { return value_.has_value(); }
  const T& value() const {
    if (!value_) throw RuntimeError(error_);
    return *value_;
  }
  const T& operator*() const { return value(); }
  const T* operator->() const { return &value(); }
  T value_or(T fallback) const { return value_ ? *value_ : std::move(fallback); }
  const std::string& error() const { return error_; }

 private:
  Expected(std::string error, int) : error_(std::move(error)) {}
  std::optional<T> value_;
  std::string error_;
};

/// Success, or an error message.
class Result {
 public:
  Result() = default;
  static Result failure(std::string error) {
    Result r;
    r.error_ = std::move(error);
    r.ok_ = false;
    return r;
  }
  explicit operator bool() const { return ok_; }
  const std::string& error() const { return error_; }

 private:
  bool ok_ = true;
  std::string error_;
};

}  // namespace dronebee::bt
