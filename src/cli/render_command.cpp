// papilio render: the flight as a PNG sequence (issue 3).
#include <csignal>
#include <iostream>
#include <regex>

#include "cli/commands.h"
#include "cli/render_job.h"
#include "cli/scene_options.h"
#include "physics/input_error.h"

namespace papilio::cli {
namespace {

std::atomic<bool> g_interrupted{false};
extern "C" void on_interrupt(int) { g_interrupted.store(true); }

struct RenderCommandOptions {
  SceneOptions scene;
  std::string output, frames, size, camera, gl = "osmesa";
  std::optional<double> fps, time_scale;
  std::optional<int> msaa, motion_blur;
  bool transparent = false, quiet = false;
  std::string sidecar;  // "", "frame" or "clip"
  bool sidecar_given = false;
  unsigned threads = 0;
};

void apply_size(const std::string& size, io::RenderConfig& rc) {
  static const std::regex form(R"((\d{1,6})x(\d{1,6}))");
  std::smatch m;
  if (!std::regex_match(size, m, form))
    throw InputError("--size '" + size + "': expected WIDTHxHEIGHT in pixels, e.g. 1280x720");
  rc.width_px = std::stoi(m[1]);
  rc.height_px = std::stoi(m[2]);
  if (rc.width_px < 1 || rc.height_px < 1)
    throw InputError("--size '" + size + "': width and height must be at least 1 pixel");
}

int run_render(const RenderCommandOptions& o) {
  RenderJobOptions job;
  job.scene = load_scene(o.scene);
  io::RenderConfig& rc = job.scene.render;
  job.output_is_default = o.output.empty() && rc.output == io::RenderConfig{}.output;
  if (!o.output.empty()) rc.output = o.output;
  if (!o.size.empty()) apply_size(o.size, rc);
  if (o.fps) {
    if (!(*o.fps > 0)) throw InputError("--fps must be > 0, got " + std::to_string(*o.fps));
    rc.fps = *o.fps;
  }
  if (o.time_scale) {
    if (!(*o.time_scale > 0)) throw InputError("--time-scale must be > 0");
    rc.time_scale = *o.time_scale;
  }
  if (o.msaa) rc.msaa = *o.msaa;
  if (o.motion_blur) rc.motion_blur_samples = *o.motion_blur;
  if (o.transparent) rc.transparent = true;
  if (!o.camera.empty()) {
    const auto mode = scene::parse_camera_mode(o.camera);
    if (!mode) throw InputError("--camera '" + o.camera + "': allowed are follow, side, fixed");
    job.scene.frame.camera.mode = *mode;
  }
  if (!o.frames.empty()) job.frames = o.frames;
  job.gl_backend = o.gl;
  job.quiet = o.quiet;
  job.encode_threads = o.threads;
  job.interrupted = &g_interrupted;
  if (o.sidecar_given) {
    if (o.sidecar.empty() || o.sidecar == "frame")
      job.sidecar = SidecarMode::per_frame;
    else if (o.sidecar == "clip")
      job.sidecar = SidecarMode::clip;
    else
      throw InputError("--sidecar '" + o.sidecar + "': allowed are frame (one JSON per frame, the default) or clip (one JSON)");
  }
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  const RenderJobResult r = run_render_job(job);
  if (r.interrupted) {
    std::cerr << "papilio: interrupted after " << r.frames_written << " frames\n";
    return 130;
  }
  return 0;
}

}  // namespace

void register_render(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<RenderCommandOptions>();
  CLI::App* c = app.add_subcommand("render", "Render the flight to a PNG sequence (headless GL)");
  add_scene_options(*c, o->scene);
  c->add_option("--output", o->output,
                "Output pattern; a run of # is the frame number (default renders/default/frame_####.png)");
  c->add_option("--frames", o->frames, "Frame range A-B[:STEP] (inclusive; default: the whole run)");
  c->add_option("--size", o->size, "WIDTHxHEIGHT in pixels (default 1280x720)");
  c->add_option("--fps", o->fps, "Frames per second of the clip (default 60)");
  c->add_option("--time-scale", o->time_scale, "Slow motion factor (4: four times slower)");
  c->add_option("--msaa", o->msaa, "Samples per pixel (default 4; 0 or 1: off)");
  c->add_option("--motion-blur", o->motion_blur, "Sub-frame poses averaged per frame (0: off)");
  c->add_option("--camera", o->camera, "follow, side or fixed (default follow)");
  c->add_flag("--transparent", o->transparent, "No sky or ground; straight alpha for compositing");
  c->add_option("--gl", o->gl, "GL backend: osmesa (default) or egl");
  c->add_option("--threads", o->threads, "PNG encode threads (default: one per core)");
  c->add_flag("--quiet", o->quiet, "No progress on stderr");
  c->add_option("--sidecar", o->sidecar,
                "Camera, pose and physics JSON: frame (one per PNG, default) or clip (one file)")
      ->expected(0, 1);
  c->callback([o, c, &action] {
    o->sidecar_given = c->count("--sidecar") > 0;
    action = [o] { return run_render(*o); };
  });
}

}  // namespace papilio::cli
