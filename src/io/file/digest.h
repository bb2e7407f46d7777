#pragma once
// FNV-1a, 64 bits: a digest that tells changed bytes from the same ones (a
// damaged copy, an edited file), not a defence against forged ones. The
// flight cache checks its body and the files it was made from with it.

#include <cstdint>
#include <span>

namespace papilio::io {

class Fnv1a64 {
 public:
  void add(std::span<const std::uint8_t> bytes) {
    for (const std::uint8_t b : bytes) {
      h_ ^= b;
      h_ *= 1099511628211ull;
    }
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 14695981039346656037ull;
};

}  // namespace papilio::io
