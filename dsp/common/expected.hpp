#pragma once
// A value or the reason there is none. The firmware does not throw: functions that can refuse
// their input return Expected<T>, and the caller decides how to report the Error.
// (C++17 has no std::expected; this is the small part of it the project needs.)

#include <string>
#include <utility>
#include <variant>

namespace nf::dsp {

struct Error {
  std::string field;    // which input was wrong, e.g. "positions[2].pitch_deg"; may be empty
  std::string message;  // what was expected, in words a user can act on
};

template <class T>
class Expected {
 public:
  Expected(T value) : v_(std::move(value)) {}      // NOLINT(google-explicit-constructor)
  Expected(Error error) : v_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

  bool has_value() const { return v_.index() == 0; }
  explicit operator bool() const { return has_value(); }

  const T& value() const& { return std::get<0>(v_); }
  T& value() & { return std::get<0>(v_); }
  T&& value() && { return std::get<0>(std::move(v_)); }
  const T& operator*() const& { return value(); }
  T& operator*() & { return value(); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }

  const Error& error() const { return std::get<1>(v_); }

 private:
  std::variant<T, Error> v_;
};

inline Error make_error(std::string field, std::string message) { return Error{std::move(field), std::move(message)}; }

}  // namespace nf::dsp
