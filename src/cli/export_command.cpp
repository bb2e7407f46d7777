// papilio export: the flight as animation files for DCC tools.
#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "anim/bake.h"
#include "base/input_error.h"
#include "cli/cast_setup.h"
#include "cli/clip_setup.h"
#include "cli/commands.h"
#include "cli/flight_setup.h"
#include "cli/frame_range.h"
#include "cli/scene_options.h"
#include "io/export/animation_export.h"
#include "io/export/chan_writer.h"
#include "io/export/fbx_export.h"
#include "io/file/file_names.h"
#include "io/file/output_folder.h"
#include "scene/camera_rig.h"

namespace papilio::cli {
namespace {

struct ExportCommandOptions {
  SceneOptions scene;
  std::string controls;
  std::string format, out;
  std::optional<std::string> frames;  // given: checked, even when empty
};

enum class ExportFormat { glb, gltf, fbx, chan };

ExportFormat parse_format(const std::string& format, const std::filesystem::path& out) {
  const std::string ext = io::lowercase_extension(out);
  std::string name = io::lowercase_ascii(format);
  if (name.empty()) {
    if (ext.size() < 2)
      throw InputError("--format is missing and --out " + out.string() +
                       " has no extension to tell it; allowed are glb, gltf, fbx, chan");
    name = ext.substr(1);
  }
  ExportFormat f;
  if (name == "glb") f = ExportFormat::glb;
  else if (name == "gltf") f = ExportFormat::gltf;
  else if (name == "fbx") f = ExportFormat::fbx;
  else if (name == "chan") f = ExportFormat::chan;
  else
    throw InputError("--format '" + name +
                     "': unknown export format; allowed are glb, gltf, fbx, chan");
  if (ext != "." + name)
    throw InputError(
        "--out " + out.string() + ": a " + name + " export must be written to a file ending in ." +
        name +
        (f == ExportFormat::chan ? " (NAME.chan gives NAME_camera.chan and NAME_body.chan)" : ""));
  return f;
}

std::filesystem::path conversion_script() {
  return std::filesystem::path(PAPILIO_SOURCE_DIR) / "src" / "tools" / "blender" / "glb_to_fbx.py";
}

int run_export(const ExportCommandOptions& o, const CommonOptions& common) {
  const std::filesystem::path out = o.out;
  const ExportFormat format = parse_format(o.format, out);
  std::error_code error;
  if (std::filesystem::is_directory(out, error))
    throw InputError("--out " + out.string() + " is an existing folder; give a file name in it");
  const io::SceneConfig sc = load_scene(o.scene);
  const io::RenderConfig& rc = sc.render;
  std::optional<CastSetup> cast_setup;
  const physics::FlightModel flight = clip_flight(sc, o.controls, &cast_setup);
  const std::optional<std::string> frames_text = o.frames;
  const FrameRange range = clip_frame_range(sc, flight, frames_text);
  // assimp's export cannot be stopped midway: at 200,000 keys it takes about
  // half a second, so Ctrl-C still ends an export within a second.
  constexpr std::size_t kMaxExportKeys = 200000;
  const std::size_t butterflies = static_cast<std::size_t>(std::max(1, cast_count(sc)));
  if (butterflies > 1 && range.count() * butterflies > kMaxExportKeys) {
    throw InputError("a flock's export holds at most " + std::to_string(kMaxExportKeys) +
                     " keys per node channel in all; " + cast_text(sc) + " x frames " +
                     std::to_string(range.first) + "-" +
                     std::to_string(range.last) + " are " +
                     std::to_string(range.count() * butterflies) +
                     ": export a part with --frames, lower --fps or export fewer butterflies");
  }
  if (range.count() > kMaxExportKeys) {
    throw InputError("an export holds at most " + std::to_string(kMaxExportKeys) +
                     " keys per node; frames " + std::to_string(range.first) + "-" +
                     std::to_string(range.last) + " are " + std::to_string(range.count()) +
                     ": export a part with --frames, or lower --fps");
  }
  const BoundModel bound = load_bound_model(sc);
  // Each butterfly is a copy of the model's node tree.
  constexpr double kMaxExportNodes = 1e6;
  const double copied_nodes = cast_parts(sc, bound, butterflies).nodes;
  if (butterflies > 1 && copied_nodes > kMaxExportNodes)
    throw InputError(cast_text(sc) + " x their models' nodes = " + std::to_string(copied_nodes) +
                     ": an export holds at most 1e6 nodes in all (export fewer butterflies "
                     "or use a model of fewer nodes)");
  // Keys are the frames' own poses: no motion-blur sub-samples.
  anim::BakeOptions bake = bake_options(rc, range.first, range.last);
  bake.motion_blur_samples = 0;
  scene::Cast cast = bake_cast(sc, flight, bake, cast_setup);
  bind_own_models(sc, bound, cast);
  const anim::Track& track = cast.camera();
  // The camera exactly as `papilio render` sets it up.
  const scene::FrameSettings frame = frame_settings(sc, bound);
  scene::check_camera_views(frame.camera, track, frame.stroke_period_s);
  if (frame.camera.mode == scene::CameraMode::fixed && frame.camera.hold_screen_fraction > 0)
    throw InputError(
        "camera.hold_screen_fraction zooms the render camera frame by frame; a glTF/FBX camera "
        "keeps one field of view, so export it with camera.hold_screen_fraction = 0");
  // Every input is checked; only now may the output's folders appear.
  io::prepare_output_folder(io::folder_of(out));

  io::AnimationExportInput in;
  in.model = &bound.model;
  in.binding = bound.binding;
  in.track = &cast.camera();
  if (cast.flock)
    for (const scene::CastMember& m : cast.members) in.flock.push_back({m.name, &m.track, m.scale, m.binding});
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
      written = paths.camera.string() + " and " +
                (paths.flock.empty() ? paths.body.string()
                                     : std::to_string(paths.flock.size()) + " bodies' files (" +
                                           paths.flock.front().string() + ", ...)");
      break;
    }
  }
  if (!common.quiet) {
    std::cerr << "papilio: wrote " << written << ": frames " << range.first << "-" << range.last
              << " (" << track.poses.size() << " keys) at " << rc.fps
              << " fps, key time = frame / fps\n";
  }
  return 0;
}

}  // namespace

void register_export(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<ExportCommandOptions>();
  CLI::App* c = app.add_subcommand(
      "export", "Export the flight as animation for DCC tools (glTF, FBX, Nuke .chan)");
  add_scene_options(*c, o->scene);
  add_controls_option(*c, o->controls);
  c->add_option("--format", o->format,
                "glb, gltf, fbx or chan (default: from the --out extension)");
  c->add_option("--out", o->out,
                "Output file (.glb, .gltf + .bin, .fbx, or NAME.chan -> NAME_camera/_body.chan)")
      ->required();
  add_key_option(*c, o->scene, "--fps", "render.fps",
                 "Keys per second (default: the scene's [render] fps, 60)");
  c->add_option("--frames", o->frames, "Frame range A-B (inclusive; default: the whole run)");
  c->callback([o, &action] {
    action = [o](const CommonOptions& common) { return run_export(*o, common); };
  });
}

}  // namespace papilio::cli
