// strata::Error: the one error type, carrying what failed and where (file, preset key, line).
#pragma once

#include <stdexcept>
#include <string>

namespace strata {

/// Exit codes of the strata command line (GDAL's convention).
enum ExitCode : int { kExitOk = 0, kExitFailure = 1, kExitUsage = 2 };

/// An error a user can act on. `where` names the file, preset key or option at fault.
class Error : public std::runtime_error {
  public:
    Error(std::string where, const std::string& what)
        : std::runtime_error(where.empty() ? what : where + ": " + what),
          where_(std::move(where)) {}
    const std::string& where() const { return where_; }

  private:
    std::string where_;
};

/// A usage error (bad option value, unknown preset key): exit code 2.
class UsageError : public Error {
  public:
    using Error::Error;
};

/// A run stopped by a signal (SIGINT, SIGTERM) between two steps: exit code 128 + signal, the
/// shell's convention (130, 143).
class Interrupted : public Error {
  public:
    Interrupted(int signal, const std::string& what) : Error("", what), signal_(signal) {}
    int signal() const { return signal_; }
    int exitCode() const { return 128 + signal_; }

  private:
    int signal_;
};

}  // namespace strata
