#pragma once
// Every file format papilio writes, in one table, chosen by name as pbrt-v4's
// Image::Write chooses by extension: a command says which kinds it writes,
// the output's extension (or --format) picks the format, and a wrong one is
// an InputError listing what that command takes.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace papilio::io {

enum class OutputFormat { png, exr, mp4, webm, mov, glb, gltf, fbx, chan, csv, json, svg };

// What a format is written as; a format may serve several (.png: frames and plots).
enum OutputKind : unsigned {
  kFrames = 1u << 0,      // a frame sequence (render)
  kVideo = 1u << 1,       // one video file (render)
  kAnimation = 1u << 2,   // an animation for DCC tools (export)
  kTrajectory = 1u << 3,  // a flight's samples (simulate --out, plan --trajectory)
  kPlot = 1u << 4,        // a figure (--plot)
};

// Its name, which is its extension after the dot ("png").
std::string_view output_format_name(OutputFormat format);

// The format named `name` (any case) among `kinds`, or none.
std::optional<OutputFormat> output_format_named(std::string_view name, unsigned kinds);

// The format `path`'s extension names among `kinds`; InputError otherwise:
// "<what> '<path>': the extension must be .csv or .json".
OutputFormat output_format_for(const std::filesystem::path& path, unsigned kinds,
                               std::string_view what);

// "glb, gltf, fbx or chan" (with `prefix` "." : ".csv or .json"): the names
// of `kinds`' formats, for messages.
std::string output_format_names(unsigned kinds, std::string_view prefix = "");

}  // namespace papilio::io
