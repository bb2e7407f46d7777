#pragma once
// The asset tools' command lines (make_butterfly, make_garden): `--name
// value` pairs and --help, each value handed to the tool's own parser, and
// the exit codes of their mains.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <functional>
#include <initializer_list>
#include <string>
#include <string_view>

#include "base/input_error.h"

namespace papilio::tools {

// `take(name, value)` reads one of `names`; InputError for another name or a
// missing value. --help prints `usage` and exits 0.
inline void parse_tool_options(
    int argc, char** argv, std::string_view usage, std::initializer_list<std::string_view> names,
    const std::function<void(std::string_view, std::string_view)>& take) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::printf("%.*s\n", static_cast<int>(usage.size()), usage.data());
      std::exit(0);
    }
    if (std::find(names.begin(), names.end(), arg) == names.end()) {
      std::string allowed;
      for (std::string_view n : names) (allowed += allowed.empty() ? "" : ", ") += n;
      throw InputError("unknown option '" + std::string(arg) + "'; allowed: " + allowed);
    }
    if (i + 1 >= argc) throw InputError(std::string(arg) + " needs a value");
    take(arg, argv[++i]);
  }
}

// A tool's main: `body` run, InputError exit 2 and any other error exit 1,
// each said on stderr after `tool`'s name.
inline int run_tool(const char* tool, const std::function<void()>& body) {
  try {
    body();
    return 0;
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s: %s\n", tool, e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: internal error: %s\n", tool, e.what());
    return 1;
  }
}

}  // namespace papilio::tools
