// make_garden: writes the shipped set (assets/garden.glb, docs/set.md).
// Deterministic: the same options give the same bytes, so the committed
// asset can be regenerated and checked.
//
//   make_garden [--out assets/garden.glb] [--seed 7]

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

#include "base/input_error.h"
#include "io/export/gltf_writer.h"
#include "tools/garden_model.h"
#include "tools/tool_options.h"

namespace {

struct Options {
  std::filesystem::path out = "assets/garden.glb";
  papilio::tools::GardenOptions garden;
};

std::uint64_t parse_seed(std::string_view text) {
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size())
    throw papilio::InputError("--seed " + std::string(text) +
                              " is not allowed; give a whole number 0..18446744073709551615");
  return value;
}

Options parse(int argc, char** argv) {
  Options options;
  papilio::tools::parse_tool_options(
      argc, argv, "usage: make_garden [--out assets/garden.glb] [--seed 7]", {"--out", "--seed"},
      [&](std::string_view name, std::string_view value) {
        if (name == "--out")
          options.out = std::string(value);
        else
          options.garden.seed = parse_seed(value);
      });
  return options;
}

}  // namespace

int main(int argc, char** argv) {
  return papilio::tools::run_tool("make_garden", [&] {
    const Options options = parse(argc, argv);
    const papilio::io::GltfFormat format = papilio::io::gltf_format_for_path(options.out);
    papilio::io::write_gltf(papilio::tools::make_garden_model(options.garden), options.out, format);
  });
}
