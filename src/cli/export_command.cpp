// papilio export: the flight as animation files for DCC tools (issue 4).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "anim/bake.h"
#include "cli/clip_setup.h"
#include "cli/commands.h"
#include "cli/scene_options.h"
#include "io/animation_export.h"
#include "io/chan_writer.h"
#include "io/fbx_export.h"
#include "io/frame_range.h"
#include "physics/input_error.h"

namespace papilio::cli {
namespace {

struct ExportCommandOptions {
  SceneOptions scene;
  std::string format, out, frames;
  std::optional<double> fps;
  std::string fps_text;  // as typed, for messages
  bool quiet = false;
};

enum class ExportFormat { glb, gltf, fbx, chan };

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

ExportFormat parse_format(const std::string& format, const std::filesystem::path& out) {
  const std::string ext = lower(out.extension().string());
  std::string name = lower(format);
  if (name.empty()) {
    if (ext.size() < 2) throw InputError("--format is missing and --out " + out.string() +
                                         " has no extension to tell it; allowed are glb, gltf, fbx, chan");
    name = ext.substr(1);
  }
  ExportFormat f;
  if (name == "glb") f = ExportFormat::glb;
  else if (name == "gltf") f = ExportFormat::gltf;
  else if (name == "fbx") f = ExportFormat::fbx;
  else if (name == "chan") f = ExportFormat::chan;
  else throw InputError("--format '" + name + "': unknown export format; allowed are glb, gltf, fbx, chan");
  if (ext != "." + name)
    throw InputError("--out " + out.string() + ": a " + name + " export must be written to a file ending in ." +
                     name + (f == ExportFormat::chan ? " (NAME.chan gives NAME_camera.chan and NAME_body.chan)" : ""));
  return f;
}

std::filesystem::path conversion_script() {
  return std::filesystem::path(PAPILIO_SOURCE_DIR) / "src" / "tools" / "blender" / "glb_to_fbx.py";
}

int run_export(const ExportCommandOptions& o) {
  const std::filesystem::path out = o.out;
  const ExportFormat format = parse_format(o.format, out);
  io::SceneConfig sc = load_scene(o.scene);
  io::RenderConfig& rc = sc.render;
  if (o.fps) {
    if (!std::isfinite(*o.fps) || !(*o.fps > 0))
      throw InputError("--fps " + o.fps_text + ": the frame rate must be a number > 0 (e.g. 24, 30, 60)");
    rc.fps = *o.fps;
  }
  const physics::FlightModel flight = physics::make_flight_model(sc.flight);
  const std::optional<std::string> frames_text =
      o.frames.empty() ? std::nullopt : std::optional<std::string>(o.frames);
  const io::FrameRange range = clip_frame_range(sc, flight, frames_text);
  if (range.step != 1)
    throw InputError("--frames " + o.frames + ": an export keys every frame of its range; give A-B without a step");
  const BoundModel bound = load_bound_model(sc);
  // Keys are the frames' own poses: no motion-blur sub-samples.
  anim::BakeOptions bake = bake_options(rc, range.first, range.last);
  bake.motion_blur_samples = 0;
  const anim::Track track = anim::bake_track(flight, bake);

  // The camera exactly as `papilio render` sets it up.
  const scene::FrameSettings frame = frame_settings(sc);
  io::AnimationExportInput in;
  in.model = &bound.model;
  in.binding = bound.binding;
  in.track = &track;
  in.camera = frame.camera;
  in.aspect_ratio = frame.aspect_ratio;
  in.stroke_period_s = frame.stroke_period_s;

  std::string written = out.string();
  switch (format) {
    case ExportFormat::glb: io::write_animated_gltf(in, out, io::GltfFormat::glb); break;
    case ExportFormat::gltf: io::write_animated_gltf(in, out, io::GltfFormat::gltf); break;
    case ExportFormat::fbx: {
      const io::FbxReport report = io::write_fbx(in, out, conversion_script());
      written += " (Blender re-import: " + std::to_string(report.body_keys) + " of " +
                 std::to_string(report.frames_expected) + " keys)";
      break;
    }
    case ExportFormat::chan: {
      const io::ChanPaths paths = io::write_chan_files(in, out);
      written = paths.camera.string() + " and " + paths.body.string();
      break;
    }
  }
  if (!o.quiet) {
    std::cerr << "papilio: wrote " << written << ": frames " << range.first << "-" << range.last << " ("
              << track.poses.size() << " keys) at " << rc.fps << " fps, key time = frame / fps\n";
  }
  return 0;
}

}  // namespace

void register_export(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<ExportCommandOptions>();
  CLI::App* c = app.add_subcommand("export", "Export the flight as animation for DCC tools (glTF, FBX, Nuke .chan)");
  add_scene_options(*c, o->scene);
  c->add_option("--format", o->format, "glb, gltf, fbx or chan (default: from the --out extension)");
  c->add_option("--out", o->out, "Output file (.glb, .gltf + .bin, .fbx, or NAME.chan -> NAME_camera/_body.chan)")
      ->required();
  c->add_option("--fps", o->fps, "Keys per second (default: the scene's [render] fps, 60)")
      ->each([o](const std::string& text) { o->fps_text = text; });
  c->add_option("--frames", o->frames, "Frame range A-B (inclusive; default: the whole run)");
  c->add_flag("--quiet", o->quiet, "Print nothing on success");
  c->callback([o, &action] { action = [o] { return run_export(*o); }; });
}

}  // namespace papilio::cli
