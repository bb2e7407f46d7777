#pragma once
// How far long work has come, told to whoever shows it (clip/progress.h on
// stderr): the items done and their total. The model's layers call it and
// know nothing of terminals; it may be called from any thread, and empty
// means nobody listens.

#include <cstdint>
#include <functional>

namespace papilio {

using ProgressCallback = std::function<void(std::int64_t done, std::int64_t total)>;

}  // namespace papilio
