#pragma once
// A failure of the machine, not of papilio or its input: a full disk, an I/O
// error, no GL context. The CLI maps it to exit code 1 and names the cause,
// keeping the words "internal error" for bugs.

#include <stdexcept>
#include <string>

namespace papilio {

class EnvironmentError : public std::runtime_error {
 public:
  explicit EnvironmentError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace papilio
