// Result<T>: a value or an Error, in the manner of vk-bootstrap's Result and
// Abseil's StatusOr. The library never prints or exits; callers decide.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <variant>

namespace noisegen {

// Usage errors are the caller's bad input (CLI exit 2); runtime errors are
// failures of Vulkan, files or the compiler (CLI exit 1). A hung device is a
// runtime error after which the Vulkan objects still in use cannot be
// destroyed: a front end should end the process (the CLI removes its
// temporaries and exits 1 at once).
enum class ErrorKind { usage, runtime };

// `message` names the request fields it is about as "{octaves}" (see
// field() below): the library does not know whether a field came from a
// command-line flag, a manifest key or a C++ caller, so each front end spells
// them its own way with errorText() (util/error_text.h).
struct Error {
  ErrorKind kind = ErrorKind::runtime;
  std::string message;
};

inline Error usageError(std::string message) { return {ErrorKind::usage, std::move(message)}; }
inline Error runtimeError(std::string message) { return {ErrorKind::runtime, std::move(message)}; }

// A reference to a request field inside an error message, e.g.
// field("octaves") + " 0: must be 1 to 16".
inline std::string field(std::string_view name) { return "{" + std::string(name) + "}"; }

template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::move(value)) {}      // NOLINT: implicit by design
  Result(Error error) : state_(std::move(error)) {}  // NOLINT: implicit by design

  bool ok() const { return state_.index() == 0; }
  explicit operator bool() const { return ok(); }

  T& value() & { return std::get<0>(state_); }
  const T& value() const& { return std::get<0>(state_); }
  T&& value() && { return std::get<0>(std::move(state_)); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

  const Error& error() const { return std::get<1>(state_); }

 private:
  std::variant<T, Error> state_;
};

// Result<void> equivalent.
struct Ok {};
using Status = Result<Ok>;
inline Status okStatus() { return Ok{}; }

}  // namespace noisegen

// Propagate an error from an expression returning Result<...>. The local's
// name is unique per use, so NG_TRY nests (e.g. inside a lambda passed to a
// call wrapped in NG_TRY) without shadowing.
#define NG_TRY_CONCAT_INNER(a, b) a##b
#define NG_TRY_CONCAT(a, b) NG_TRY_CONCAT_INNER(a, b)
#define NG_TRY_IMPL(expr, name)     \
  do {                              \
    auto name = (expr);             \
    if (!name) return name.error(); \
  } while (0)
#define NG_TRY(expr) NG_TRY_IMPL(expr, NG_TRY_CONCAT(ng_try_result_, __COUNTER__))
