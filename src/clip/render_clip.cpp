#include "clip/render_clip.h"

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "anim/bake.h"
#include "base/image_average.h"
#include "base/input_error.h"
#include "base/number_text.h"
#include "base/stop_request.h"
#include "clip/cast.h"
#include "clip/clip.h"
#include "clip/exr_frame.h"
#include "clip/meadow_footprint.h"
#include "clip/progress.h"
#include "io/file/file_names.h"
#include "io/file/output_file.h"
#include "io/file/output_folder.h"
#include "io/file/output_format.h"
#include "io/frames/frame_claims.h"
#include "io/frames/frame_pattern.h"
#include "io/frames/frame_sidecar.h"
#include "io/frames/frame_writer.h"
#include "io/video/video_format.h"
#include "io/video/video_writer.h"
#include "render/frame/gl_memory.h"
#include "render/gl/gl_context.h"
#include "render/renderer.h"
#include "scene/camera_rig.h"
#include "scene/cast.h"
#include "scene/frame_builder.h"
#include "scene/model_merge.h"
#include "scene/pose_transforms.h"

namespace papilio::clip {
namespace {

// A frame's pixels (3.7 MB at 720p) are freed on an encode thread while the
// next frame's are made. Left to glibc's sliding thresholds, the heap top was
// given back and faulted in again every frame: 300 page faults a frame, 5 %
// of a 720p render's wall time. Fixed thresholds keep it: buffers up to
// 32 MB (glibc's largest) come from the heap, trimmed only past 256 MB free.
void keep_frame_buffers_on_the_heap() {
  static std::once_flag once;
  std::call_once(once, [] {
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
  });
}

io::VideoWriterOptions video_options(const io::RenderConfig& rc) {
  io::VideoWriterOptions v;
  v.width_px = rc.width_px;
  v.height_px = rc.height_px;
  v.fps = rc.fps;
  v.crf = rc.video_crf;
  return v;
}

// A flock's frames: every member's items are drawn (bounded per frame), and
// a clip sidecar holds every member on every frame in one JSON document.
void check_flock_frames(const io::SceneConfig& sc, const BoundModel& bound, std::size_t frames,
                        bool clip_sidecar) {
  const int count = cast_count(sc);
  if (count == 0) return;
  constexpr double kMaxDrawItems = 2e6;        // ~0.4 GB of items and instances a frame
  constexpr double kMaxClipSidecarRows = 2e5;  // ~0.3 GB of JSON
  const double items = cast_parts(sc, bound, count).meshes;
  if (items > kMaxDrawItems)
    throw InputError(cast_text(sc) + " x their models' meshes = " + message_number(items) +
                     " draws a frame; at most 2e6 (lower flock.count or use a model of fewer "
                     "meshes)");
  const double rows = static_cast<double>(count) * static_cast<double>(frames);
  if (clip_sidecar && rows > kMaxClipSidecarRows)
    throw InputError("--sidecar clip with " + cast_text(sc) + " x " + std::to_string(frames) +
                     " frames holds " + message_number(rows) +
                     " butterfly rows; at most 2e5 in one file (use --sidecar frame, or fewer "
                     "--frames)");
}

// One video file for the frames, named as Blender names a movie when the
// pattern has a run of '#' (io/frames/frame_pattern.h).
std::filesystem::path video_path(const io::FramePattern& pattern,
                                 const std::vector<std::int64_t>& frames) {
  return pattern.has_frame_number() ? pattern.path_for_range(frames.front(), frames.back())
                                    : std::filesystem::path(pattern.text());
}

// Every file a render writes, checked before any work: a folder of that
// name, or a folder that cannot be made or written, is an InputError.
void check_output_paths(const RenderOptions& o, const io::FramePattern& pattern, bool video,
                        const std::vector<std::int64_t>& frames) {
  if (o.sidecar == SidecarMode::clip)
    io::check_output_file(io::clip_sidecar_path_for(pattern), "--sidecar clip");
  if (video) return io::check_output_file(video_path(pattern, frames), "--output");
  io::check_output_file(pattern.path_for(frames.front()), "--output");
  std::error_code error;
  if (!std::filesystem::is_directory(pattern.folder(), error)) return;  // made later, empty
  std::size_t checked = 0;
  for (const std::int64_t f : frames) {
    if (++checked % 4096 == 0) throw_if_stop_requested();
    const std::filesystem::path image = pattern.path_for(f);
    if (std::filesystem::is_directory(image, error))
      throw InputError("--output " + pattern.text() + ": frame " + std::to_string(f) + "'s file " +
                       image.string() +
                       " is an existing folder; remove it or choose another "
                       "pattern");
    if (o.sidecar == SidecarMode::per_frame &&
        std::filesystem::is_directory(io::sidecar_path_for(image), error))
      throw InputError("--sidecar: frame " + std::to_string(f) + "'s sidecar " +
                       io::sidecar_path_for(image).string() + " is an existing folder");
  }
}

// Everything a user can get wrong, checked before the first frame.
struct CheckedJob {
  Clip clip;
  io::FramePattern pattern;
  std::optional<io::VideoFormat> video;  // set: one video file instead of a frame sequence
  bool exr = false;                      // multi-layer EXR frames (clip/exr_frame.h)
};

CheckedJob check_job(const RenderOptions& o) {
  const io::SceneConfig& sc = o.scene;
  io::FramePattern pattern(sc.render.output);
  // The output's extension picks PNG or EXR frames, or one video file.
  const io::OutputFormat format =
      io::output_format_for(sc.render.output, io::kFrames | io::kVideo, "render.output");
  std::optional<io::VideoFormat> video =
      io::video_format_for(sc.render.output, sc.render.transparent);
  const bool exr = format == io::OutputFormat::exr;
  if (sc.render.passes.given && !exr)
    throw InputError("render.passes: only an EXR output takes passes; " + sc.render.output +
                     " is not a .exr (PNG and video frames are the beauty)");
  if (sc.render.exr_compression_given && !exr)
    throw InputError("render.exr_compression: only an EXR output is compressed so; " +
                     sc.render.output + " is not a .exr");
  if (sc.render.video_crf_given && (!video || video->codec == io::VideoCodec::prores_4444))
    throw InputError(
        "render.video_crf: only H.264 (.mp4) and VP9 (.webm) video take a "
        "constant quality; " +
        sc.render.output + (video ? " is ProRes 4444, whose quality is fixed" : " is not a video"));
  if (video) {
    io::check_video_options(*video, video_options(sc.render), sc.render.output);
    if (o.sidecar == SidecarMode::per_frame || o.no_overwrite || o.placeholders)
      throw InputError(std::string(o.sidecar == SidecarMode::per_frame ? "--sidecar frame"
                                   : o.no_overwrite                    ? "--no-overwrite"
                                                                       : "--placeholders") +
                       " is for frame sequences; " + sc.render.output + " is one " +
                       io::video_format_name(*video) +
                       " file (use --sidecar clip for its camera and poses)");
  }
  // The output's folder before any work; its files once the frames are known.
  io::check_output_folder_can_be_made(pattern.folder(), "--output " + pattern.text());
  ClipRequest request;
  request.controls_file = o.controls_file;
  request.frames = o.frames;
  request.quiet = o.quiet;
  request.allow_misses = o.allow_misses;
  // Motion vectors look one frame ahead, Blender's Vector also one back.
  request.next_frame = exr && (sc.render.passes.motion || sc.render.passes.vector);
  request.previous_frame = exr && sc.render.passes.vector;
  request.check = [&](const ClipOutline& outline) {
    if (!video) pattern.check_frame_count(outline.frames.size());
    check_output_paths(o, pattern, video.has_value(), outline.frames);
    check_flock_frames(sc, outline.bound, outline.frames.size(), o.sidecar == SidecarMode::clip);
  };
  request.with_set = true;
  request.cache_file = o.cache_file;
  request.source_scene_file = o.source_scene_file;
  request.source_overrides = o.source_overrides;
  Clip clip = prepare_clip(sc, request);
  return {std::move(clip), std::move(pattern), std::move(video), exr};
}

// The set's meshes and textures count in the GL memory check with the
// render's own buffers (render/frame/gl_memory.h).
void check_set_memory(const SceneSet& set, const render::RenderSettings& s) {
  if (set.pieces.empty()) return;
  const double buffers =
      render::gl_buffer_bytes({s.width, s.height, s.msaa, s.linear_output, s.data_pass_samples});
  const double model = set_gl_bytes(set);
  if (buffers + model > render::kMaxGlBufferBytes)
    throw InputError(
        set.file.string() + ": the set's meshes and textures need about " +
        message_number(std::round(model / (1 << 20))) + " MB of GL memory beside the render's " +
        message_number(std::round(buffers / (1 << 20))) + " MB; at most " +
        message_number(render::kMaxGlBufferBytes / (1 << 20)) +
        " MB in all: keep fewer nodes (set.nodes), smaller textures, or a smaller render");
}

// What the renderer uploads: the cast's model, then the set's (empty without one).
scene::Model drawn_model(const Clip& clip) {
  if (clip.set.pieces.empty()) return {};
  scene::Model model = clip.bound.model;
  scene::append_model(model, clip.set.model, {});
  return model;
}

// The set in every frame, its meshes after the cast's, and the sun's map
// wide enough to cast the whole set's shadows (up to 12 m about the focus:
// past that its texels would blur the butterfly's own).
void add_set(scene::FrameSettings& frame, const Clip& clip) {
  frame.set_items = set_draw_items(clip.set, static_cast<int>(clip.bound.model.meshes.size()));
  if (frame.environment.style == scene::EnvironmentStyle::meadow)
    frame.environment.bare_cells = std::make_shared<const scene::BareCells>(meadow_bare_cells(
        clip.set.solids, frame.environment.ground_height_m, frame.environment.seed));
  const double diagonal_m = glm::length(clip.set.max_m - clip.set.min_m);
  frame.shadow_radius_m =
      static_cast<float>(std::max<double>(frame.shadow_radius_m, std::min(diagonal_m, 12.0)));
}

// Where finished frames go: the PNG encode pool, or one video's encoder.
class FrameOutput {
 public:
  FrameOutput(const CheckedJob& job, const io::RenderConfig& rc, unsigned encode_threads,
              FrameProgress& progress) {
    if (job.video) {
      io::VideoWriterOptions v = video_options(rc);
      // A video takes every frame asked, in order: the k-th encoded is frames[k].
      v.on_encoded = [&progress, &frames = job.clip.frames, encoded = std::size_t{0}]() mutable {
        progress.written(frames[std::min(encoded++, frames.size() - 1)]);
      };
      video_.emplace(video_path(job.pattern, job.clip.frames), *job.video, std::move(v));
    } else {
      io::FrameWriterOptions o;
      o.on_written = [&progress](std::int64_t frame) { progress.written(frame); };
      o.with_alpha = rc.transparent;
      o.encode_threads = encode_threads;
      // An EXR frame with every pass is ~75 MB at 720p: one waiting per
      // worker is enough to keep them busy, and bounds the memory.
      if (job.exr) o.queue_capacity = 1;
      png_.emplace(job.pattern, o);
    }
  }
  void submit(std::int64_t frame, Image&& image, std::string sidecar_text,
              std::filesystem::path sidecar_path) {
    if (video_)
      video_->submit(std::move(image));
    else
      png_->submit(frame, std::move(image), std::move(sidecar_text), std::move(sidecar_path));
  }
  void submit_encoded(std::int64_t frame, std::function<std::vector<std::uint8_t>()> encode,
                      std::string sidecar_text, std::filesystem::path sidecar_path) {
    png_->submit_encoded(frame, std::move(encode), std::move(sidecar_text),
                         std::move(sidecar_path));
  }
  void cancel() { video_ ? video_->cancel() : png_->cancel(); }
  void finish() { video_ ? video_->finish() : png_->finish(); }
  std::int64_t frames_written() const {
    return video_ ? video_->frames_written() : png_->frames_written();
  }
  std::uint64_t bytes_written() const {
    return video_ ? video_->bytes_written() : png_->bytes_written();
  }

 private:
  std::optional<io::FrameWriter> png_;
  std::optional<io::VideoWriter> video_;
};

io::FrameSidecar make_sidecar(std::int64_t frame, const std::filesystem::path& image,
                              const io::RenderConfig& rc, const scene::FrameDrawList& draw,
                              const BoundModel& bound, const scene::Cast& cast, std::size_t index) {
  io::FrameSidecar s;
  s.frame = frame;
  s.image = image.filename().string();
  s.width_px = rc.width_px;
  s.height_px = rc.height_px;
  s.camera = draw.camera;
  auto placed = [&](const scene::CastMember& m) {
    const scene::ModelBinding& binding = m.binding_or(bound.binding);
    io::SidecarButterfly b;
    b.name = m.name;
    b.scale = m.scale;
    b.pose = m.track.poses[index];
    const auto world = scene::butterfly_node_transforms(bound.model, binding, b.pose, m.scale);
    auto at = [&world](int node) {
      return node >= 0 ? world[static_cast<std::size_t>(node)] : glm::mat4(1.0f);
    };
    b.body_to_world = at(binding.body);
    b.left_wing_to_world = at(binding.left_wing);
    b.right_wing_to_world = at(binding.right_wing);
    return b;
  };
  if (cast.flock) {
    for (const scene::CastMember& m : cast.members) s.flock.push_back(placed(m));
    s.pose = cast.camera().poses[index];
    return s;
  }
  const io::SidecarButterfly one = placed(cast.members.front());
  s.body_to_world = one.body_to_world;
  s.left_wing_to_world = one.left_wing_to_world;
  s.right_wing_to_world = one.right_wing_to_world;
  s.pose = one.pose;
  return s;
}

// A frame's views: its own draw list, or one per sub-frame pose of its
// shutter, each seen from its own point of the lens's aperture when the
// camera has a depth of field (focused on the frame's body). Calls each(view)
// in order; true when there were several, to be averaged.
template <typename Each>
bool for_each_view(const BoundModel& bound, const scene::Cast& cast, std::size_t index,
                   const scene::FrameDrawList& draw, const scene::FrameSettings& frame,
                   Each&& each) {
  const anim::Track& track = cast.camera();
  const anim::Pose& pose = track.poses[index];
  const double radius = scene::aperture_radius_m(frame.camera.lens, draw.camera.vertical_fov_rad);
  const bool blur = !track.shutter_samples.empty();
  if (!blur && radius == 0) {
    each(draw);
    return false;
  }
  const int count =
      blur ? static_cast<int>(track.shutter_samples[index].size()) : frame.camera.dof_samples;
  std::vector<scene::CameraView> lens_views;
  if (radius > 0)
    lens_views = scene::aperture_views(draw.camera, pose.body_position_m, radius, count);
  for (int k = 0; k < count; ++k) {
    throw_if_stop_requested();  // up to 64 sub-frames: a frame can take seconds
    scene::FrameDrawList d =
        scene::build_cast_frame(bound.model, bound.binding, cast, index, blur ? k : -1, frame);
    if (radius > 0) d.camera = lens_views[static_cast<std::size_t>(k)];
    each(d);
  }
  return true;
}

// One frame's image: its view, or the mean of its views in linear light.
Image render_frame(render::Renderer& renderer, const BoundModel& bound, const scene::Cast& cast,
                   std::size_t index, const scene::FrameDrawList& draw,
                   const scene::FrameSettings& frame) {
  std::vector<Image> views;
  const bool averaged = for_each_view(bound, cast, index, draw, frame,
                                      [&](const auto& d) { views.push_back(renderer.render(d)); });
  return averaged ? average_images(views) : std::move(views.front());
}

// render_frame's linear twin for EXR: the same views, averaged in float.
void render_linear_frame(render::Renderer& renderer, const BoundModel& bound,
                         const scene::Cast& cast, std::size_t index,
                         const scene::FrameDrawList& draw, const scene::FrameSettings& frame,
                         LinearImage& out) {
  LinearImage sub;
  int count = 0;
  const bool averaged = for_each_view(bound, cast, index, draw, frame, [&](const auto& d) {
    if (count++ == 0) return renderer.render_linear(d, out);
    renderer.render_linear(d, sub);
    for (std::size_t i = 0; i < out.values.size(); ++i) out.values[i] += sub.values[i];
  });
  if (!averaged) return;
  const float inv = 1.0f / static_cast<float>(count);
  for (float& v : out.values) v *= inv;
}

// EXR frames are tens of MB of floats: their buffers are reused once a frame
// is written, instead of faulting fresh pages in (and zeroing them) for every
// frame. Holds as many as are in flight, so memory stays flat.
class ExrFramePool {
 public:
  std::shared_ptr<ExrFrameData> take() {
    std::unique_ptr<ExrFrameData> data;
    {
      std::lock_guard lock(state_->mutex);
      if (!state_->free.empty()) {
        data = std::move(state_->free.back());
        state_->free.pop_back();
      }
    }
    if (!data) data = std::make_unique<ExrFrameData>();
    // Returned, not deleted, when the encoder drops its last reference.
    return std::shared_ptr<ExrFrameData>(data.release(), [state = state_](ExrFrameData* d) {
      try {
        std::lock_guard lock(state->mutex);
        state->free.emplace_back(d);
      } catch (...) {
        delete d;  // a deleter must not throw: no room to keep it, so free it
      }
    });
  }

 private:
  struct State {
    std::mutex mutex;
    std::vector<std::unique_ptr<ExrFrameData>> free;
  };
  std::shared_ptr<State> state_ = std::make_shared<State>();
};

// One EXR frame's layers, rendered on the GL thread; encoded by the pool.
std::shared_ptr<ExrFrameData> render_exr_frame(ExrFramePool& pool, render::Renderer& renderer,
                                               const RenderOptions& o, const CheckedJob& job,
                                               std::size_t index, const scene::FrameDrawList& draw,
                                               const scene::FrameSettings& frame) {
  const io::RenderConfig& rc = o.scene.render;
  std::shared_ptr<ExrFrameData> data = pool.take();
  data->passes = rc.passes;
  data->camera = draw.camera;
  data->sensor_height_mm = frame.camera.lens.sensor_height_mm;
  data->mattes.body = o.scene.model.body_node;
  data->mattes.left_wing = o.scene.model.left_wing_node;
  data->mattes.right_wing = o.scene.model.right_wing_node;
  data->mattes.butterflies.clear();
  if (job.clip.cast.flock)
    for (const scene::CastMember& m : job.clip.cast.members)
      data->mattes.butterflies.push_back(m.name);
  data->mattes.set_nodes = job.clip.set.node_names;
  if (rc.passes.beauty)
    render_linear_frame(renderer, job.clip.bound, job.clip.cast, index, draw, frame, data->beauty);
  if (rc.passes.depth || rc.passes.motion || rc.passes.vector || rc.passes.cryptomatte) {
    // One frame later and one earlier; the clip's last frame has no next
    // one, its first no previous one: there it stands still.
    auto at = [&](std::size_t i) {
      return scene::build_cast_frame(job.clip.bound.model, job.clip.bound.binding, job.clip.cast, i,
                                     -1, frame);
    };
    const scene::FrameDrawList next =
        at(std::min(index + 1, job.clip.cast.camera().poses.size() - 1));
    const scene::FrameDrawList previous = at(index == 0 ? 0 : index - 1);
    if (!data->data) data->data.emplace();
    render::DataPassInput input = data_pass_input(previous, draw, next, data->mattes);
    input.distance_and_motion = rc.passes.depth || rc.passes.motion || rc.passes.vector;
    input.previous_motion = rc.passes.vector;
    input.mattes = rc.passes.cryptomatte;
    renderer.render_data(draw, input, *data->data);
  }
  return data;
}

}  // namespace

RenderResult render_clip(const RenderOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  keep_frame_buffers_on_the_heap();
  const io::RenderConfig& rc = o.scene.render;

  // Stage 1: check every input, and the GL limits (size, samples, memory)
  // by building the renderer; only then make the output folder.
  FrameProgress progress(o.progress, o.quiet);
  progress.status("preparing the clip (the flight, its bake, the cameras)");
  const CheckedJob job = check_job(o);
  const anim::Track& track = job.clip.cast.camera();
  scene::FrameSettings frame = job.clip.settings;
  // EXR holds scene-linear light: the exposure applies, the tone curve is the compositor's.
  if (job.exr) frame.environment.filmic = false;
  auto context = render::create_gl_context(render::parse_gl_backend(o.gl_backend));
  // The data passes draw one sample a pixel, or the msaa's for the mattes.
  const int data_pass_samples =
      !job.exr                ? 0
      : rc.passes.cryptomatte ? std::max(1, rc.msaa)
                              : (rc.passes.depth || rc.passes.motion || rc.passes.vector ? 1 : 0);
  const render::RenderSettings settings{rc.width_px,
                                        rc.height_px,
                                        rc.msaa,
                                        job.exr,
                                        data_pass_samples,
                                        job.clip.cast.flock,
                                        static_cast<int>(job.clip.bound.model.meshes.size())};
  check_set_memory(job.clip.set, settings);
  if (!job.clip.set.pieces.empty()) add_set(frame, job.clip);
  // The merged copy lives only while it is uploaded (a 1M-triangle set's is 44 MB).
  render::Renderer renderer = [&] {
    const scene::Model set_and_cast = drawn_model(job.clip);
    return render::Renderer(
        *context, job.clip.set.pieces.empty() ? job.clip.bound.model : set_and_cast, settings);
  }();
  io::prepare_output_folder(job.pattern.folder());

  // Stage 2: frame claims (declared first, so they outlive the encode pool
  // whose writes replace them), and the encode pool.
  io::FrameClaims claims(o.no_overwrite, o.placeholders);
  ExrFramePool exr_buffers;  // its buffers outlive the writer that holds them
  FrameOutput writer(job, rc, o.encode_threads, progress);
  progress.start(static_cast<std::int64_t>(job.clip.frames.size()));

  RenderResult result;
  result.gl_renderer = context->renderer();
  result.gl_version = context->version();

  // Stage 3: draw each frame (and its sidecar) and hand it to the encoders.
  std::vector<io::FrameSidecar> clip_sidecars;
  for (const std::int64_t f : job.clip.frames) {
    if (stop_requested()) {
      writer.cancel();
      result.interrupted = true;
      break;
    }
    if (!job.video && !claims.take(job.pattern.path_for(f))) {
      progress.skipped(f);
      continue;
    }
    const auto i = static_cast<std::size_t>(f - track.first_frame);
    const scene::FrameDrawList draw = scene::build_cast_frame(
        job.clip.bound.model, job.clip.bound.binding, job.clip.cast, i, -1, frame);
    std::string sidecar_text;
    std::filesystem::path sidecar_path;
    if (o.sidecar != SidecarMode::none) {
      io::FrameSidecar side =
          make_sidecar(f, job.pattern.path_for(f), rc, draw, job.clip.bound, job.clip.cast, i);
      if (o.sidecar == SidecarMode::per_frame) {
        nlohmann::ordered_json j = io::sidecar_json(side);
        j["fps"] = rc.fps;
        j["time_scale"] = rc.time_scale;
        sidecar_text = j.dump(1) + "\n";
        sidecar_path = io::sidecar_path_for(job.pattern.path_for(f));
      } else {
        clip_sidecars.push_back(std::move(side));
      }
    }
    // A stop inside a frame's sub-frames (motion blur, depth of field) ends
    // the run as a stop between frames does: what is written stays, a
    // video is finalized with its frames so far, and the progress says so.
    try {
      if (job.exr) {
        const io::ExrCompression compression =
            rc.exr_dwaa ? io::ExrCompression::dwaa : io::ExrCompression::zip;
        std::shared_ptr<const ExrFrameData> data =
            render_exr_frame(exr_buffers, renderer, o, job, i, draw, frame);
        writer.submit_encoded(
            f, [data, compression] { return encode_exr_frame(*data, compression); },
            std::move(sidecar_text), std::move(sidecar_path));
      } else {
        Image image = render_frame(renderer, job.clip.bound, job.clip.cast, i, draw, frame);
        if (job.video)
          writer.submit(f, std::move(image), {}, {});
        else
          writer.submit(f, std::move(image), std::move(sidecar_text), std::move(sidecar_path));
      }
    } catch (const Interrupted&) {
      writer.cancel();
      result.interrupted = true;
      break;
    }
    progress.submitted();
  }

  // Stage 4: wait for the encoders (after a stop, for the frames already being
  // written, so the count below is what is on disk); the clip sidecar and the
  // summary only for a whole run.
  writer.finish();
  if (!result.interrupted) {
    if (o.sidecar == SidecarMode::clip)
      io::write_json_atomically(io::clip_sidecar_path_for(job.pattern),
                                io::clip_sidecar_json(clip_sidecars, rc.fps, rc.time_scale));
    progress.finish(static_cast<std::int64_t>(claims.skipped()));
  } else {
    progress.interrupted();
  }
  result.frames_written = writer.frames_written();
  result.bytes_written = writer.bytes_written();
  result.frames_skipped = static_cast<std::int64_t>(claims.skipped());
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace papilio::clip
