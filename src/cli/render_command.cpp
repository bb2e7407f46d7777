// papilio render: a scene's clip as PNG or EXR frames, or one video file.
#include <algorithm>
#include <iostream>
#include <memory>
#include <regex>

#include "base/input_error.h"
#include "base/stop_request.h"
#include "cli/app.h"
#include "cli/commands.h"
#include "cli/scene_options.h"
#include "clip/flight.h"
#include "clip/render_clip.h"

namespace papilio::cli {
namespace {

struct RenderCommandOptions {
  SceneOptions scene;
  std::string controls;
  std::string cache;
  std::string frames, size, gl = "osmesa";
  std::string sidecar;  // "", "frame" or "clip"
  std::string progress = "human";
  bool sidecar_given = false;
  bool frames_given = false;
  unsigned threads = 0;
  bool no_overwrite = false, placeholders = false;
  bool allow_misses = false;
};

// --size WxH sets render.width_px and render.height_px; their keys check the numbers.
void add_size_overrides(const std::string& size, SceneOptions& scene) {
  static const std::regex form(R"(([^x]+)x([^x]+))");
  std::smatch m;
  if (!std::regex_match(size, m, form))
    throw InputError("--size '" + size + "': expected WIDTHxHEIGHT in pixels, e.g. 1280x720");
  scene.flags.push_back({"render.width_px", m[1], false, "--size " + size + " (width)"});
  scene.flags.push_back({"render.height_px", m[2], false, "--size " + size + " (height)"});
}

clip::SidecarMode sidecar_mode(const RenderCommandOptions& o) {
  if (!o.sidecar_given) return clip::SidecarMode::none;
  if (o.sidecar.empty() || o.sidecar == "frame") return clip::SidecarMode::per_frame;
  if (o.sidecar == "clip") return clip::SidecarMode::clip;
  throw InputError("--sidecar '" + o.sidecar +
                   "': allowed are frame (one JSON per frame, the default) or clip (one JSON)");
}

int run_render(RenderCommandOptions o, const CommonOptions& common) {
  if (!o.size.empty()) add_size_overrides(o.size, o.scene);
  clip::RenderOptions job;
  job.scene = load_scene(o.scene);
  job.controls_file = o.controls;
  job.cache_file = o.cache;
  job.source_scene_file = o.scene.scene_file;
  job.source_overrides = source_overrides(o.scene);
  if (o.frames_given) job.frames = o.frames;  // "" is an error, not the whole clip
  job.gl_backend = o.gl;
  job.quiet = common.quiet;
  job.progress = clip::parse_progress_format(o.progress);
  job.encode_threads = o.threads;
  job.sidecar = sidecar_mode(o);
  job.no_overwrite = o.no_overwrite;
  job.placeholders = o.placeholders;
  job.allow_misses = o.allow_misses;
  // One clip file from a process that renders only some frames would hold only those.
  if (job.sidecar == clip::SidecarMode::clip && (job.no_overwrite || job.placeholders)) {
    throw InputError(
        "--sidecar clip writes one file for the whole run, so it cannot be shared with "
        "--no-overwrite or --placeholders; use --sidecar frame (one JSON beside each PNG)");
  }
  const clip::RenderResult r = clip::render_clip(job);
  if (r.interrupted) {
    std::cerr << "papilio: interrupted by " << signal_name(stop_signal()) << " after "
              << r.frames_written << " frames\n";
    return exit_code_for_stop();
  }
  return kExitOk;
}

// With --progress openjd, any error of the run (the scene, the options, the
// render) is also an openjd_fail line, which marks the task failed; the
// error itself still goes to stderr with its exit code (app.cpp).
int run_render_telling_openjd(const RenderCommandOptions& o, const CommonOptions& common) {
  try {
    return run_render(o, common);
  } catch (const Interrupted&) {
    throw;  // a stop, not a failure
  } catch (const std::exception& e) {
    if (o.progress == "openjd") {
      std::string line = e.what();
      std::replace(line.begin(), line.end(), '\n', ' ');
      std::cout << "openjd_fail: " << line << std::endl;
    }
    throw;
  }
}

}  // namespace

void register_render(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<RenderCommandOptions>();
  CLI::App* c = app.add_subcommand(
      "render", "Render the flight to PNG or EXR frames, or a video (headless GL)");
  SceneOptions& s = o->scene;
  add_scene_options(*c, s);
  add_controls_option(*c, o->controls);
  add_cache_option(*c, o->cache);
  add_allow_misses_flag(*c, o->allow_misses);
  add_key_option(
      *c, s, "--output", "render.output",
      "Output pattern; a run of # is the frame number (default renders/default/frame_####.png); "
      "missing folders are created",
      /*is_string=*/true);
  c->add_option("--frames", o->frames,
                "Frames to render: a list of A, A-B or A-B:STEP (inclusive), e.g. 0,30,300-310:2 "
                "(default: the whole run)");
  c->add_option("--size", o->size, "WIDTHxHEIGHT in pixels (default 1280x720)");
  add_key_option(*c, s, "--fps", "render.fps", "Frames per second of the clip (default 60)");
  add_key_option(*c, s, "--time-scale", "render.time_scale",
                 "Slow motion factor (4: four times slower)");
  add_key_option(*c, s, "--msaa", "render.msaa", "Samples per pixel (default 4; 0 or 1: off)");
  add_key_option(*c, s, "--motion-blur", "render.motion_blur_samples",
                 "Sub-frame poses averaged per frame (0: off)");
  add_key_option(*c, s, "--camera", "camera.mode",
                 "follow, side, fixed, static or orbit (default follow)",
                 /*is_string=*/true);
  add_key_flag(*c, s, "--transparent", "render.transparent",
               "No sky or ground; straight alpha for compositing");
  c->add_option("--gl", o->gl, "GL backend: osmesa (default) or egl");
  c->add_option("--threads", o->threads, "PNG encode threads, 1 to 256 (default: one per core)")
      ->check(CLI::Range(1u, 256u));
  c->add_flag("--no-overwrite", o->no_overwrite,
              "Skip frames whose file exists (finished, or claimed by another process)");
  c->add_flag(
      "--placeholders", o->placeholders,
      "Claim each frame with an empty file while rendering it, so processes can share a folder");
  c->add_option("--progress", o->progress,
                "human (default: a line on stderr), openjd (openjd_progress and openjd_status "
                "lines on stdout) or json (an object a finished frame on stdout)");
  c->add_option("--sidecar", o->sidecar,
                "Camera, pose and physics JSON: frame (one per PNG, default) or clip (one file)")
      ->expected(0, 1);
  c->callback([o, c, &action] {
    o->sidecar_given = c->count("--sidecar") > 0;
    o->frames_given = c->count("--frames") > 0;
    action = [o](const CommonOptions& common) { return run_render_telling_openjd(*o, common); };
  });
}

}  // namespace papilio::cli
