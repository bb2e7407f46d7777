#pragma once
// A clip's cast, kept in a flight cache (io/cache/flight_cache.h) and read
// back, so render and export neither plan nor fly (docs/farm.md "A flight
// cache"). The cache says what it was made for as lines of text: the scene
// file's digest, every --set and flag that can change the cast, the files
// the flight reads (model, set, guide, wind, controls), and the timing keys
// its poses depend on (render.fps, time_scale, motion blur, shutter, pitch
// smoothing). A run that differs in any of them is refused, naming it; keys
// that only change the look (size, samples, camera, ground colour, output)
// do not count.

#include <filesystem>
#include <string>
#include <vector>

#include "clip/clip.h"
#include "io/cache/flight_cache.h"
#include "io/scene/scene_config.h"

namespace papilio::clip {

// Where a command's scene came from, as its command line gave it.
struct SceneSource {
  std::string scene_file;              // empty: the embedded default scene
  std::vector<std::string> overrides;  // "section.key=value": --set and the flags, in order
};

// Whether a key changes only the look of frames, never the cast's poses.
bool look_only_key(const std::string& key);

// The cache's identity lines for this scene, source, controls file and
// --allow-misses. InputError when a file it reads cannot be read.
std::vector<std::string> cache_identity(const io::SceneConfig& scene, const SceneSource& source,
                                        const std::string& controls_file, bool allow_misses);

// InputError naming `file` and the first line that differs, both ways.
void check_cache_identity(const std::vector<std::string>& cached,
                          const std::vector<std::string>& now, const std::filesystem::path& file);

// The whole clip's cast (prepare_clip with every frame, motion blur as the scene asks).
io::FlightCache make_flight_cache(const Clip& clip, std::vector<std::string> identity);

// prepare_clip's Clip from a cache already checked against this run: the
// model and the set as the scene gives them, the frames asked (within the
// cache's), the cast's poses over their span and the camera checked on them.
Clip clip_from_cache(const io::SceneConfig& scene, const ClipRequest& request,
                     const io::FlightCache& cache);

}  // namespace papilio::clip
