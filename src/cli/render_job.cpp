#include "cli/render_job.h"

#include <chrono>

#include "anim/bake.h"
#include "cli/clip_setup.h"
#include "cli/progress.h"
#include "io/frame_pattern.h"
#include "io/frame_range.h"
#include "io/frame_sidecar.h"
#include "io/frame_writer.h"
#include "physics/input_error.h"
#include "render/gl_context.h"
#include "render/renderer.h"
#include "scene/frame_builder.h"
#include "scene/image_average.h"
#include "scene/pose_transforms.h"

namespace papilio::cli {


std::filesystem::path clip_sidecar_path(const std::string& pattern) {
  std::filesystem::path p(pattern);
  std::string name = p.filename().string();
  const auto last = name.find_last_of('#');
  if (last != std::string::npos) {
    auto first = last;
    while (first > 0 && name[first - 1] == '#') --first;
    name.replace(first, last - first + 1, "clip");
  }
  p.replace_filename(name);
  p.replace_extension(".json");
  return p;
}

namespace {

io::FrameSidecar make_sidecar(std::int64_t frame, const std::filesystem::path& image,
                              const io::RenderConfig& rc, const scene::FrameDrawList& draw,
                              const scene::Model& model, const scene::ModelBinding& binding,
                              const anim::Pose& pose) {
  io::FrameSidecar s;
  s.frame = frame;
  s.image = image.filename().string();
  s.width_px = rc.width_px;
  s.height_px = rc.height_px;
  s.camera = draw.camera;
  const auto world = scene::node_world_transforms(model, binding, pose);
  auto at = [&world](int node) { return node >= 0 ? world[static_cast<std::size_t>(node)] : glm::mat4(1.0f); };
  s.body_to_world = at(binding.body);
  s.left_wing_to_world = at(binding.left_wing);
  s.right_wing_to_world = at(binding.right_wing);
  s.pose = pose;
  return s;
}

}  // namespace

RenderJobResult run_render_job(const RenderJobOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const io::SceneConfig& sc = o.scene;
  const io::RenderConfig& rc = sc.render;

  // Everything a user can get wrong is checked before the first frame.
  const physics::FlightModel flight = physics::make_flight_model(sc.flight);
  const io::FrameRange range = clip_frame_range(sc, flight, o.frames);
  const std::vector<std::int64_t> frames = range.frames();
  const io::FramePattern pattern(rc.output);
  pattern.check_frame_count(frames.size());
  if (o.output_is_default) std::filesystem::create_directories(pattern.folder());
  io::check_output_folder(pattern.folder());
  const BoundModel bound = load_bound_model(sc);
  const scene::Model& model = bound.model;
  const scene::ModelBinding& binding = bound.binding;

  const anim::Track track = anim::bake_track(flight, bake_options(rc, range.first, frames.back()));
  const scene::FrameSettings frame = frame_settings(sc);

  auto context = render::create_gl_context(render::parse_gl_backend(o.gl_backend));
  render::Renderer renderer(*context, model, {rc.width_px, rc.height_px, rc.msaa});

  io::FrameWriterOptions writer_options;
  writer_options.with_alpha = rc.transparent;
  writer_options.encode_threads = o.encode_threads;
  io::FrameWriter writer(pattern, writer_options);
  ProgressReporter progress(static_cast<std::int64_t>(frames.size()), "render", o.quiet);

  RenderJobResult result;
  result.gl_renderer = context->renderer();
  result.gl_version = context->version();
  std::vector<scene::Image> sub_frames;
  std::vector<io::FrameSidecar> sidecars;
  std::int64_t done = 0;
  for (const std::int64_t f : frames) {
    if (o.interrupted && o.interrupted->load()) {
      writer.cancel();
      result.interrupted = true;
      break;
    }
    const auto i = static_cast<std::size_t>(f - track.first_frame);
    const anim::Pose& pose = track.poses[i];
    scene::Image image;
    const scene::FrameDrawList draw = scene::build_frame(model, binding, track, pose, pose, frame);
    if (o.sidecar != SidecarMode::none) {
      io::FrameSidecar side = make_sidecar(f, pattern.path_for(f), rc, draw, model, binding, pose);
      if (o.sidecar == SidecarMode::per_frame) {
        nlohmann::ordered_json j = io::sidecar_json(side);
        j["fps"] = rc.fps;
        j["time_scale"] = rc.time_scale;
        io::write_json_atomically(io::sidecar_path_for(pattern.path_for(f)), j);
      } else {
        sidecars.push_back(std::move(side));
      }
    }
    if (track.shutter_samples.empty()) {
      image = renderer.render(draw);
    } else {
      sub_frames.clear();
      for (const anim::Pose& sub : track.shutter_samples[i])
        sub_frames.push_back(renderer.render(scene::build_frame(model, binding, track, sub, pose, frame)));
      image = scene::average_images(sub_frames);
    }
    writer.submit(f, std::move(image));
    progress.update(static_cast<std::size_t>(++done));
  }
  if (!result.interrupted) writer.finish();
  if (!result.interrupted && o.sidecar == SidecarMode::clip)
    io::write_json_atomically(clip_sidecar_path(rc.output),
                              io::clip_sidecar_json(sidecars, rc.fps, rc.time_scale));
  if (!result.interrupted) progress.finish();
  result.frames_written = writer.frames_written();
  result.bytes_written = writer.bytes_written();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace papilio::cli
