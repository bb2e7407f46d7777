// make_butterfly: writes the default butterfly asset (assets/butterfly.glb).
// Deterministic: the same options give the same bytes, so the committed asset
// can be regenerated and checked.
//
//   make_butterfly [--out assets/butterfly.glb] [--wing-length-m 0.055]

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

#include "base/input_error.h"
#include "io/export/gltf_writer.h"
#include "tools/butterfly_model.h"
#include "tools/tool_options.h"

namespace {

struct Options {
  std::filesystem::path out = "assets/butterfly.glb";
  papilio::tools::ButterflyOptions butterfly;
};

double parse_length(std::string_view text) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value) ||
      value < 0.005 || value > 0.5) {
    throw papilio::InputError("--wing-length-m " + std::string(text) +
                              " is not allowed; give a length in metres between 0.005 and 0.5");
  }
  return value;
}

Options parse(int argc, char** argv) {
  Options options;
  papilio::tools::parse_tool_options(
      argc, argv, "usage: make_butterfly [--out assets/butterfly.glb] [--wing-length-m 0.055]",
      {"--out", "--wing-length-m"}, [&](std::string_view name, std::string_view value) {
        if (name == "--out")
          options.out = std::string(value);
        else
          options.butterfly.wing_length_m = parse_length(value);
      });
  return options;
}

}  // namespace

int main(int argc, char** argv) {
  return papilio::tools::run_tool("make_butterfly", [&] {
    const Options options = parse(argc, argv);
    const papilio::io::GltfFormat format =
        papilio::io::gltf_format_for_path(options.out);  // fail fast
    const papilio::scene::Model model = papilio::tools::make_butterfly_model(options.butterfly);
    papilio::io::write_gltf(model, options.out, format);
  });
}
