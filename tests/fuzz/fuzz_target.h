#pragma once
// A fuzz target's one entry point (libFuzzer's), and what a finding is: any
// exception other than InputError (bad input, exit 2) escapes and aborts, as
// do crashes, sanitizer reports and hangs.

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace papilio::fuzz {

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace papilio::fuzz
