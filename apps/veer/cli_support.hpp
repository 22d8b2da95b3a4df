#pragma once

#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>

namespace veer::cli {

/// Exit codes of the veer tool.
enum ExitCode : int {
  kOk = 0,
  kFailure = 1,   ///< the command ran but its outcome is a failure (e.g. a collision was found)
  kBadInput = 2,  ///< unusable input: unknown option, missing/corrupt file, invalid field
};

/// State a command's callback reports back to main(): its exit code.
struct Context {
  int exit_code{kOk};
};

/// Thrown by commands for a usage problem that is not a file's fault (e.g. conflicting options).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace veer::cli
