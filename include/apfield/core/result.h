#pragma once

#include <cassert>
#include <utility>
#include <variant>

namespace apfield {

/// Either a value or the error that prevented it: what functions at apfield's edges return
/// (std::expected is C++23; this is the small part of it apfield needs).
template <class T, class E>
class Result {
 public:
  Result(T value) : content_(std::in_place_index<0>, std::move(value)) {}  // NOLINT: implicit
  Result(E error) : content_(std::in_place_index<1>, std::move(error)) {}  // NOLINT: implicit

  /// True when the result holds a value.
  bool ok() const { return content_.index() == 0; }
  explicit operator bool() const { return ok(); }

  /// The value. Precondition: ok().
  const T& value() const& {
    assert(ok());
    return std::get<0>(content_);
  }
  T&& value() && {
    assert(ok());
    return std::get<0>(std::move(content_));
  }

  /// The error. Precondition: !ok().
  const E& error() const {
    assert(!ok());
    return std::get<1>(content_);
  }

 private:
  std::variant<T, E> content_;
};

}  // namespace apfield
