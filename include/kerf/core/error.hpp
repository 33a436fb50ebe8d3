#pragma once
// The three ways a kerf run can fail, each with its own exit code so batch scripts can
// tell a bad deck (fix the input) from an unstable run (fix the model) from a bug.
#include <stdexcept>
#include <string>

namespace kerf {

enum ExitCode : int { kExitOk = 0, kExitInternal = 1, kExitInput = 2, kExitGuard = 3 };

/// Anything unexpected: a library call that failed, an invariant that broke.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

/// Bad input found before any compute: names the deck key path, the value and what is
/// allowed.
class InputError : public Error {
 public:
  InputError(std::string key_path, std::string message)
      : Error(key_path.empty() ? message : key_path + ": " + message),
        key_path_(std::move(key_path)),
        message_(std::move(message)) {}
  const std::string& key_path() const { return key_path_; }
  /// What is wrong with the key, without the key path.
  const std::string& message() const { return message_; }

 private:
  std::string key_path_;
  std::string message_;
};

/// A run that went unstable or lost particles: names the step, the particle and the
/// limit that was passed.
class GuardError : public Error {
 public:
  explicit GuardError(const std::string& what) : Error(what) {}
};

}  // namespace kerf
