#pragma once
// The message of the InputError a call throws, or "no InputError": lets a test
// assert on what a user would read.

#include <string>

#include "base/input_error.h"

namespace papilio::testing {

template <typename F>
std::string input_error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

}  // namespace papilio::testing
