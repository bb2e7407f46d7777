#pragma once
// Bad user input (scene values, options, files): the CLI maps it to exit code 2.
// The message must name the file, key or value and say what is allowed.
// Lives in the bottom layer so every layer can throw it.

#include <stdexcept>
#include <string>

namespace papilio {

class InputError : public std::invalid_argument {
 public:
  explicit InputError(const std::string& message) : std::invalid_argument(message) {}
};

}  // namespace papilio
