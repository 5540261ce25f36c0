// Status and Result<T>: how errors travel inside affmap without exceptions.
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace affmap {

/// Error classes; the server maps each one to an HTTP status.
enum class ErrorCode {
  kOk = 0,
  kInvalidArgument,   ///< malformed input (HTTP 400)
  kInvalidValue,      ///< well-formed but unacceptable values (HTTP 422)
  kUnsupported,       ///< a format or feature we do not read (HTTP 415)
  kTooLarge,          ///< over a configured limit (HTTP 413)
  kNotFound,          ///< missing file or resource (HTTP 404)
  kConflict,          ///< state does not allow it (HTTP 409)
  kIo,                ///< the file system failed
  kNoSpace,           ///< the disk is full (HTTP 507)
  kUnavailable,       ///< busy or shutting down; try again later (HTTP 503)
  kInternal,          ///< a bug
};

/// Name of an error code as used in JSON error bodies ("invalid_argument", ...).
const char* ErrorCodeName(ErrorCode code);

/// The outcome of an operation: ok, or an error code with a message for people.
class Status {
 public:
  Status() = default;
  Status(ErrorCode code, std::string message) : code_(code), message_(std::move(message)) {}

  /// The success value.
  static Status Ok() { return {}; }

  bool ok() const { return code_ == ErrorCode::kOk; }
  ErrorCode code() const { return code_; }
  const std::string& message() const { return message_; }
  /// "code: message", for logs and the command line.
  std::string ToString() const;

 private:
  ErrorCode code_ = ErrorCode::kOk;
  std::string message_;
};

/// A value of type T or the Status that explains why there is none.
template <typename T>
class Result {
 public:
  Result(T value) : state_(std::move(value)) {}            // NOLINT: implicit by design
  Result(Status status) : state_(std::move(status)) {}     // NOLINT: implicit by design
  Result(ErrorCode code, std::string message) : state_(Status(code, std::move(message))) {}

  bool ok() const { return std::holds_alternative<T>(state_); }
  /// The error; Status::Ok() when there is a value.
  Status status() const { return ok() ? Status::Ok() : std::get<Status>(state_); }
  T& value() & { return std::get<T>(state_); }
  const T& value() const& { return std::get<T>(state_); }
  T&& value() && { return std::get<T>(std::move(state_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

 private:
  std::variant<T, Status> state_;
};

}  // namespace affmap
