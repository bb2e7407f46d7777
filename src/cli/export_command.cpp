// papilio export: the flight as animation files for DCC tools.
#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "base/input_error.h"
#include "base/number_text.h"
#include "cli/commands.h"
#include "cli/scene_options.h"
#include "clip/cast.h"
#include "clip/clip.h"
#include "io/export/animation_export.h"
#include "io/export/chan_writer.h"
#include "io/export/fbx_export.h"
#include "io/file/file_names.h"
#include "io/file/output_file.h"
#include "io/file/output_folder.h"
#include "io/file/output_format.h"
#include "scene/camera_rig.h"

namespace papilio::cli {
namespace {

struct ExportCommandOptions {
  SceneOptions scene;
  std::string controls;
  std::string cache;
  std::string format, out;
  std::optional<std::string> frames;  // given: checked, even when empty
  bool allow_misses = false;
};

using io::OutputFormat;

// --format, or the --out extension: one of io/file/output_format.h's animations.
OutputFormat parse_format(const std::string& format, const std::filesystem::path& out) {
  const std::string ext = io::lowercase_extension(out);
  std::string name = io::lowercase_ascii(format);
  const std::string allowed = io::output_format_names(io::kAnimation);
  if (name.empty()) {
    if (ext.size() < 2)
      throw InputError("--format is missing and --out " + out.string() +
                       " has no extension to tell it; allowed are " + allowed);
    name = ext.substr(1);
  }
  const std::optional<OutputFormat> f = io::output_format_named(name, io::kAnimation);
  if (!f)
    throw InputError("--format '" + name + "': unknown export format; allowed are " + allowed);
  if (ext != "." + name)
    throw InputError(
        "--out " + out.string() + ": a " + name + " export must be written to a file ending in ." +
        name +
        (*f == OutputFormat::chan ? " (NAME.chan gives NAME_camera.chan and NAME_body.chan)" : ""));
  return *f;
}

std::filesystem::path conversion_script() {
  return std::filesystem::path(PAPILIO_SOURCE_DIR) / "src" / "tools" / "blender" / "glb_to_fbx.py";
}

// assimp's export cannot be stopped midway: at 200,000 keys it takes about
// half a second, so Ctrl-C still ends an export within a second.
constexpr std::size_t kMaxExportKeys = 200000;
// Each butterfly is a copy of the model's node tree.
constexpr double kMaxExportNodes = 1e6;

// An export's own bounds: keys per node channel, nodes copied in all.
void check_export_size(const io::SceneConfig& sc, const clip::ClipOutline& outline) {
  const std::size_t keys = outline.frames.size();
  const std::string frames = "frames " + std::to_string(outline.frames.front()) + "-" +
                             std::to_string(outline.frames.back());
  const std::size_t butterflies = static_cast<std::size_t>(std::max(1, clip::cast_count(sc)));
  if (butterflies > 1 && keys * butterflies > kMaxExportKeys) {
    throw InputError("a flock's export holds at most " + std::to_string(kMaxExportKeys) +
                     " keys per node channel in all; " + clip::cast_text(sc) + " x " + frames +
                     " are " + std::to_string(keys * butterflies) +
                     ": export a part with --frames, lower --fps or export fewer butterflies");
  }
  if (keys > kMaxExportKeys) {
    throw InputError("an export holds at most " + std::to_string(kMaxExportKeys) +
                     " keys per node; " + frames + " are " + std::to_string(keys) +
                     ": export a part with --frames, or lower --fps");
  }
  const double copied_nodes = clip::cast_parts(sc, outline.bound, butterflies).nodes;
  if (butterflies > 1 && copied_nodes > kMaxExportNodes)
    throw InputError(clip::cast_text(sc) +
                     " x their models' nodes = " + message_number(copied_nodes) +
                     ": an export holds at most 1e6 nodes in all (export fewer butterflies "
                     "or use a model of fewer nodes)");
}

// Every file the export writes, checked before any work: a folder of its
// name, or a folder that cannot be made, is an InputError.
void check_export_outputs(const io::SceneConfig& sc, const std::filesystem::path& out,
                          OutputFormat format) {
  io::check_output_file(out, "--out");
  if (format == OutputFormat::gltf)
    io::check_output_file(out.parent_path() / (out.stem().string() + ".bin"), "--out's buffer");
  if (format != OutputFormat::chan) return;
  std::vector<io::ExportedButterfly> named;
  auto add = [&named](std::string name) {
    io::ExportedButterfly b;
    b.name = std::move(name);
    named.push_back(std::move(b));
  };
  for (const io::ButterflyInstance& b : sc.instances) add(b.name);
  for (int k = 0; sc.instances.empty() && k < sc.flock.count; ++k)
    add(clip::flock_member_name(static_cast<std::size_t>(k)));
  const io::ChanPaths paths = io::chan_paths_for(out, named);
  io::check_output_file(paths.camera, "--out's camera");
  if (named.empty()) io::check_output_file(paths.body, "--out's body");
  for (const std::filesystem::path& p : paths.flock) io::check_output_file(p, "--out's bodies");
}

int run_export(const ExportCommandOptions& o, const CommonOptions& common) {
  const std::filesystem::path out = o.out;
  const OutputFormat format = parse_format(o.format, out);
  const io::SceneConfig sc = load_scene(o.scene);
  check_export_outputs(sc, out, format);
  const io::RenderConfig& rc = sc.render;
  if (sc.frame.camera.mode == scene::CameraMode::fixed && sc.frame.camera.hold_screen_fraction > 0)
    throw InputError(
        "camera.hold_screen_fraction zooms the render camera frame by frame; a glTF/FBX camera "
        "keeps one field of view, so export it with camera.hold_screen_fraction = 0");
  // The camera exactly as `papilio render` sets it up; keys are the frames'
  // own poses, no motion-blur sub-samples.
  clip::ClipRequest request;
  request.controls_file = o.controls;
  request.cache_file = o.cache;
  request.source_scene_file = o.scene.scene_file;
  request.source_overrides = source_overrides(o.scene);
  request.frames = o.frames;
  request.one_range = true;
  request.motion_blur = false;
  request.quiet = common.quiet;
  request.allow_misses = o.allow_misses;
  request.check = [&sc](const clip::ClipOutline& outline) { check_export_size(sc, outline); };
  const clip::Clip prepared = clip::prepare_clip(sc, request);
  const clip::BoundModel& bound = prepared.bound;
  const scene::Cast& cast = prepared.cast;
  const anim::Track& track = cast.camera();
  const scene::FrameSettings& frame = prepared.settings;
  const clip::FrameRange range{prepared.frames.front(), prepared.frames.back(), 1};
  // Every input is checked; only now may the output's folders appear.
  io::prepare_output_folder(io::folder_of(out));

  io::AnimationExportInput in;
  in.model = &bound.model;
  in.binding = bound.binding;
  in.track = &cast.camera();
  if (cast.flock)
    for (const scene::CastMember& m : cast.members)
      in.flock.push_back({m.name, &m.track, m.scale, m.binding});
  in.camera = frame.camera;
  in.aspect_ratio = frame.aspect_ratio;
  in.stroke_period_s = frame.stroke_period_s;

  std::string written = out.string();
  switch (format) {
    case OutputFormat::glb:
      io::write_animated_gltf(in, out, io::GltfFormat::glb);
      break;
    case OutputFormat::gltf:
      io::write_animated_gltf(in, out, io::GltfFormat::gltf);
      break;
    case OutputFormat::fbx: {
      const io::FbxReport report = io::write_fbx(in, out, conversion_script());
      written += " (Blender re-import: " + std::to_string(report.body_keys) + " of " +
                 std::to_string(report.frames_expected) + " keys)";
      break;
    }
    case OutputFormat::chan: {
      const io::ChanPaths paths = io::write_chan_files(in, out);
      written = paths.camera.string() + " and " +
                (paths.flock.empty() ? paths.body.string()
                                     : std::to_string(paths.flock.size()) + " bodies' files (" +
                                           paths.flock.front().string() + ", ...)");
      break;
    }
    default:  // parse_format gives only the animation formats
      throw std::logic_error("export: not an animation format");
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
  add_cache_option(*c, o->cache);
  add_allow_misses_flag(*c, o->allow_misses);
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
