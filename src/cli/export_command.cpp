// papilio export: the flight as animation files for DCC tools (issue 4).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "anim/bake.h"
#include "cli/commands.h"
#include "cli/render_job.h"
#include "cli/scene_options.h"
#include "io/animation_export.h"
#include "io/chan_writer.h"
#include "io/fbx_export.h"
#include "io/frame_range.h"
#include "io/model_binding.h"
#include "io/model_import.h"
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
  const std::int64_t clip_frames = anim::frame_count(flight, rc.fps, rc.time_scale);
  const io::FrameRange range = o.frames.empty() ? io::whole_clip(0, clip_frames) : io::parse_frame_range(o.frames);
  if (range.step != 1)
    throw InputError("--frames " + o.frames + ": an export keys every frame of its range; give A-B without a step");
  io::check_within_clip(range, 0, clip_frames);

  const std::filesystem::path model_file = model_path(sc);
  const scene::Model model = io::load_model(model_file);
  const scene::ModelBinding binding = io::bind_model_nodes(model, sc.model.body_node, sc.model.left_wing_node,
                                                           sc.model.right_wing_node, model_file.string());
  anim::BakeOptions bake;
  bake.fps = rc.fps;
  bake.time_scale = rc.time_scale;
  bake.first_frame = range.first;
  bake.last_frame = range.last;
  bake.pitch_smoothing_s = rc.pitch_smoothing_s;
  const anim::Track track = anim::bake_track(flight, bake);

  // The camera exactly as `papilio render` sets it up (render_job.cpp).
  io::AnimationExportInput in;
  in.model = &model;
  in.binding = binding;
  in.track = &track;
  in.camera = sc.frame.camera;
  in.aspect_ratio = static_cast<double>(rc.width_px) / rc.height_px;
  in.stroke_period_s = 1.0 / sc.flight.stroke.frequency_hz;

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
