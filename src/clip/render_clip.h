#pragma once
// `papilio render` as a library call: a scene's clip (clip.h) -> draw lists
// -> GL -> PNG or EXR frames, or one video file. The GL thread draws while an
// encode pool compresses and writes, joined by a bounded queue so memory
// stays flat whatever the clip's length.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "clip/frame_progress.h"
#include "io/scene/scene_config.h"

namespace papilio::clip {

enum class SidecarMode { none, per_frame, clip };

struct RenderOptions {
  io::SceneConfig scene;              // [render] etc. already holds overrides
  std::string controls_file;          // a control schedule to replay; empty: the scene's flight
  std::optional<std::string> frames;  // a --frames list ("0,30,300-310:2"); empty: the whole clip
  std::string gl_backend = "osmesa";
  bool quiet = false;
  ProgressFormat progress = ProgressFormat::human;  // --progress: how the frames' progress is told
  bool allow_misses = false;                        // a planned [path] may miss its waypoints
  unsigned encode_threads = 0;                      // 0: one per core
  bool no_overwrite = false;  // skip frames whose file exists (io/frames/frame_claims.h)
  bool placeholders = false;  // claim each frame with an empty file while rendering it
  SidecarMode sidecar = SidecarMode::none;  // JSON camera/pose metadata beside the frames
  // --cache: the cast from this flight cache (clip/cast_cache.h), checked
  // against the scene as the command line gave it.
  std::filesystem::path cache_file;
  std::string source_scene_file;
  std::vector<std::string> source_overrides;
};

struct RenderResult {
  std::int64_t frames_written = 0;
  std::uint64_t bytes_written = 0;
  std::int64_t frames_skipped = 0;  // on disk already, or claimed by another process
  double seconds = 0;
  bool interrupted = false;  // stop_requested() ended it early (frames on disk are whole)
  std::string gl_renderer;
  std::string gl_version;
};

RenderResult render_clip(const RenderOptions& options);

}  // namespace papilio::clip
