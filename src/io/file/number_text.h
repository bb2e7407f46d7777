#pragma once
// Numbers in the text files papilio writes (trajectories, control schedules):
// the shortest text that reads back to the same double, so a file replays bit
// for bit. Numbers in messages are base/number_text.h's.

#include <charconv>
#include <string>

namespace papilio::io {

inline void append_number(std::string& out, double v) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  out.append(buffer, r.ptr);
}

}  // namespace papilio::io
