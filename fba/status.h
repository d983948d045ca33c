// Status: the error type of every library layer. The libraries never throw; they return a
// [[nodiscard]] Status (or Result<T>) and callers propagate it with FBA_RETURN_IF_ERROR.
// Exceptions are reserved for tools/.
#pragma once

#include <string>
#include <utility>
#include <optional>

namespace fba {

enum class StatusCode {
  kOk = 0,
  kInvalidArgument,  // caller passed something the API does not accept
  kParseError,       // malformed text input (.fap, timeline, model file)
  kBitstreamError,   // malformed or corrupt bitstream
  kUnsupported,      // well-formed but uses a feature this toolkit does not implement
  kOutOfRange,       // a value cannot be represented (quantiser range, int32, ...)
  kIoError,          // file system or pipe failure
  kTruncated,        // input ended before the structure did
};

class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}

  static Status Ok() { return {}; }

  bool ok() const { return code_ == StatusCode::kOk; }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }
  void IgnoreError() const {}

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

inline Status ParseError(std::string msg) { return {StatusCode::kParseError, std::move(msg)}; }
inline Status BitstreamError(std::string msg) { return {StatusCode::kBitstreamError, std::move(msg)}; }
inline Status Unsupported(std::string msg) { return {StatusCode::kUnsupported, std::move(msg)}; }
inline Status OutOfRange(std::string msg) { return {StatusCode::kOutOfRange, std::move(msg)}; }
inline Status InvalidArgument(std::string msg) { return {StatusCode::kInvalidArgument, std::move(msg)}; }
inline Status IoError(std::string msg) { return {StatusCode::kIoError, std::move(msg)}; }
inline Status Truncated(std::string msg) { return {StatusCode::kTruncated, std::move(msg)}; }

// Result<T>: a value or the Status explaining why there is none.
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : value_(std::move(value)) {}            // NOLINT: implicit by design
  Result(Status status) : status_(std::move(status)) {}    // NOLINT: implicit by design

  bool ok() const { return status_.ok(); }
  const Status& status() const { return status_; }
  T& value() & { return *value_; }
  const T& value() const& { return *value_; }
  T&& value() && { return std::move(*value_); }
  T* operator->() { return &*value_; }
  const T* operator->() const { return &*value_; }
  T& operator*() & { return *value_; }
  const T& operator*() const& { return *value_; }

 private:
  Status status_;
  std::optional<T> value_;
};

}  // namespace fba

#define FBA_STATUS_CONCAT_INNER(a, b) a##b
#define FBA_STATUS_CONCAT(a, b) FBA_STATUS_CONCAT_INNER(a, b)

// Propagates a non-ok Status to the caller.
#define FBA_RETURN_IF_ERROR(expr)                    \
  do {                                               \
    ::fba::Status fba_status_tmp_ = (expr);          \
    if (!fba_status_tmp_.ok()) return fba_status_tmp_; \
  } while (0)

// FBA_ASSIGN_OR_RETURN(auto x, MakeX()): binds the value or propagates the error.
#define FBA_ASSIGN_OR_RETURN(lhs, expr)                                   \
  auto FBA_STATUS_CONCAT(fba_result_, __LINE__) = (expr);                 \
  if (!FBA_STATUS_CONCAT(fba_result_, __LINE__).ok())                     \
    return FBA_STATUS_CONCAT(fba_result_, __LINE__).status();             \
  lhs = std::move(FBA_STATUS_CONCAT(fba_result_, __LINE__)).value()
