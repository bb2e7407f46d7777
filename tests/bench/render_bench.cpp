// End-to-end render throughput and peak memory: the default scene through
// clip::render_clip (bake -> GL draw -> readback -> PNG encode pool -> files),
// exactly what `papilio render` does. Not a test: it prints figures and is
// never run by ctest.
//
// Targets (2-core machine, Mesa llvmpipe): >= 20 fps at 1280x720 msaa 4,
// >= 10 fps at 1920x1080 msaa 4, peak memory < 200 MB whatever the clip length;
// flocks at 1280x720 msaa 4, physics included: 200 >= 15 fps, 1000 >= 5 fps.
//
// Each run happens in a fresh child process (fork before any GL or thread is
// made), so its peak resident memory (VmHWM, /proc/self/status) is that run's
// alone, like one `papilio render` invocation. fps = frames / render_clip's
// own wall time (it includes loading the model, baking the track and creating
// the GL context: a few tens of ms). The figures printed are medians over the
// repetitions; min and max are shown beside them.
//
// Run:  build/tests/bench/papilio_render_bench [--reps N] [--frames A-B]
//                                              [--long-frames A-B] [--gl osmesa|egl]
//                                              [--encode-threads N] [--no-long]
// Output PNGs go to a temporary folder that is removed after each run.

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "clip/cast_cache.h"
#include "clip/render_clip.h"
#include "generated_sets.h"
#include "io/cache/flight_cache.h"
#include "io/export/gltf_writer.h"
#include "io/scene/scene_file.h"

namespace {

namespace fs = std::filesystem;

struct Case {
  int width = 1280;
  int height = 720;
  int msaa = 4;
  std::string frames = "0-239";
  std::string output = "frame_####.png";  // clip.mp4: one H.264 video
  bool all_passes = false;                // EXR: beauty, depth, motion and cryptomatte
  int flock = 0;                // [flock] count: the physics of every member is in the time
  double duration_s = 20;       // simulation.duration_s (a flock's physics runs all of it)
  std::string scene_file = {};  // a scene of its own (its fps, path and set), or the default
  std::string set_file = {};    // a [set] file for the default scene, set.offset_m below
  glm::dvec3 set_offset_m{0.0};
  std::string cache_file = {};  // a flight cache to take the cast from (made for `flock`)
};

struct Figures {
  bool ok = false;
  double fps = 0;               // frames / wall seconds of render_clip
  double cpu_ms_per_frame = 0;  // process CPU time (all threads) / frames
  double peak_mb = 0;           // VmHWM, MiB
  long long frames = 0;
  double mean_png_kb = 0;  // bytes written per frame
  double total_mb = 0;     // all bytes written
  double seconds = 0;      // render_clip's wall time: prepare, plan, trims, bake, draw, write
};

double vm_hwm_mib() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // kB
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // kB on Linux
}

double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// The overrides a cache for case `c` is made and checked with (the bench
// sets the scene's keys directly; the cache's identity hears them so).
std::vector<std::string> cache_overrides(const Case& c) {
  char duration[64];
  std::snprintf(duration, sizeof duration, "simulation.duration_s=%.17g", c.duration_s);
  return {"flock.count=" + std::to_string(c.flock), duration};
}

// The cast of case `c`'s whole clip into `file` (simulate --cache); MiB written.
double make_cache(const Case& c, const fs::path& file) {
  papilio::io::SceneConfig scene = papilio::io::load_scene(std::nullopt);
  scene.flock.count = c.flock;
  scene.flight.simulation.duration_s = c.duration_s;
  const std::vector<std::string> overrides = cache_overrides(c);
  std::vector<std::string> identity =
      papilio::clip::cache_identity(scene, {"", overrides}, "", false);
  const papilio::clip::Clip clip = papilio::clip::prepare_clip(scene, {});
  papilio::io::write_flight_cache(papilio::clip::make_flight_cache(clip, std::move(identity)),
                                  file);
  return static_cast<double>(fs::file_size(file)) / (1 << 20);
}

// Runs in the child process.
Figures run_once(const Case& c, const std::string& gl, unsigned encode_threads) {
  const fs::path dir =
      fs::temp_directory_path() / ("papilio_render_bench_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  papilio::clip::RenderOptions job;
  job.scene = papilio::io::load_scene(c.scene_file.empty() ? std::nullopt
                                                           : std::optional<fs::path>(c.scene_file));
  if (!c.set_file.empty()) {
    job.scene.set.file = c.set_file;
    job.scene.set.offset_m = c.set_offset_m;
  }
  job.scene.render.width_px = c.width;
  job.scene.render.height_px = c.height;
  job.scene.render.msaa = c.msaa;
  job.scene.render.output = (dir / c.output).string();
  if (c.all_passes)
    job.scene.render.passes = papilio::io::RenderPasses{
        .beauty = true, .depth = true, .motion = true, .cryptomatte = true, .given = true};
  job.scene.flock.count = c.flock;
  if (c.scene_file.empty()) job.scene.flight.simulation.duration_s = c.duration_s;
  if (!c.cache_file.empty()) {
    job.cache_file = c.cache_file;
    job.source_overrides = cache_overrides(c);
  }
  job.frames = c.frames;
  job.gl_backend = gl;
  job.quiet = true;
  job.encode_threads = encode_threads;
  const double cpu0 = process_cpu_seconds();
  const papilio::clip::RenderResult r = papilio::clip::render_clip(job);
  const double cpu = process_cpu_seconds() - cpu0;
  Figures f;
  f.frames = r.frames_written;
  f.fps = static_cast<double>(r.frames_written) / r.seconds;
  f.cpu_ms_per_frame = 1e3 * cpu / static_cast<double>(std::max<long long>(1, r.frames_written));
  f.peak_mb = vm_hwm_mib();
  f.mean_png_kb = static_cast<double>(r.bytes_written) / 1024.0 /
                  static_cast<double>(std::max<long long>(1, r.frames_written));
  f.total_mb = static_cast<double>(r.bytes_written) / (1024.0 * 1024.0);
  f.seconds = r.seconds;
  f.ok = r.frames_written > 0 && !r.interrupted;
  fs::remove_all(dir);
  return f;
}

// Forks, runs one job in the child, reads its figures back through a pipe.
Figures run_in_child(const Case& c, const std::string& gl, unsigned encode_threads) {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
  std::fflush(nullptr);
  const pid_t child = fork();
  if (child < 0) throw std::runtime_error("fork failed");
  if (child == 0) {
    close(fds[0]);
    Figures f;
    try {
      f = run_once(c, gl, encode_threads);
    } catch (const std::exception& e) {
      std::cerr << "render job failed: " << e.what() << "\n";
      f.ok = false;
    }
    const ssize_t n = write(fds[1], &f, sizeof f);
    close(fds[1]);
    _exit(n == static_cast<ssize_t>(sizeof f) ? 0 : 1);
  }
  close(fds[1]);
  Figures f;
  std::size_t got = 0;
  auto* bytes = reinterpret_cast<char*>(&f);
  while (got < sizeof f) {
    const ssize_t n = read(fds[0], bytes + got, sizeof f - got);
    if (n <= 0) break;
    got += static_cast<std::size_t>(n);
  }
  close(fds[0]);
  int status = 0;
  waitpid(child, &status, 0);
  if (got != sizeof f || !WIFEXITED(status) || WEXITSTATUS(status) != 0) f.ok = false;
  return f;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Summary {
  double fps = 0, fps_min = 0, fps_max = 0, cpu_ms = 0, peak_mb = 0, peak_max_mb = 0, png_kb = 0,
         total_mb = 0;
  long long frames = 0;
};

Summary measure(const Case& c, int reps, const std::string& gl, unsigned encode_threads) {
  std::vector<double> fps, cpu, peak;
  Summary s;
  for (int i = 0; i < reps; ++i) {
    const Figures f = run_in_child(c, gl, encode_threads);
    if (!f.ok) throw std::runtime_error("a render run failed");
    fps.push_back(f.fps);
    cpu.push_back(f.cpu_ms_per_frame);
    peak.push_back(f.peak_mb);
    s.frames = f.frames;
    s.png_kb = f.mean_png_kb;
    s.total_mb = f.total_mb;
  }
  s.fps = median(fps);
  s.fps_min = *std::min_element(fps.begin(), fps.end());
  s.fps_max = *std::max_element(fps.begin(), fps.end());
  s.cpu_ms = median(cpu);
  s.peak_mb = median(peak);
  s.peak_max_mb = *std::max_element(peak.begin(), peak.end());
  return s;
}

// Issue 25's latency: the wall time until frame 0 is on disk, from the call
// (scene read, flock made and trimmed, baked as far as frame 0 needs);
// target_s 0: a row for scale.
void print_first_frame_row(const std::string& label, const Case& c, int reps, const std::string& gl,
                           unsigned encode_threads, double target_s) {
  std::vector<double> seconds, peak;
  for (int i = 0; i < reps; ++i) {
    const Figures f = run_in_child(c, gl, encode_threads);
    if (!f.ok) throw std::runtime_error("a render run failed");
    seconds.push_back(f.seconds);
    peak.push_back(f.peak_mb);
  }
  const double s = median(seconds);
  const std::string verdict =
      target_s <= 0  ? "for scale"
      : s < target_s ? "target < " + std::to_string(target_s).substr(0, 4) + " s: meets target"
                     : "target < " + std::to_string(target_s).substr(0, 4) + " s: ABOVE TARGET";
  std::printf(
      "%-16s frame 0 of a %g s clip x%d  %7.2f s (min %7.2f max %7.2f)  peak %7.1f MB  %s\n",
      label.c_str(), c.duration_s, reps, s, *std::min_element(seconds.begin(), seconds.end()),
      *std::max_element(seconds.begin(), seconds.end()), median(peak), verdict.c_str());
  std::fflush(stdout);
}

// Memory: under `peak_cap_mb` at any clip length (the long-clip rows repeat
// a short row over 5x the frames, so the two peaks show it stays flat).
void print_row(const std::string& label, const Case& c, int reps, const Summary& s,
               double fps_target, double peak_cap_mb = 200.0) {
  std::printf(
      "%-16s %4dx%-4d msaa %d frames %-8s x%d  fps %6.2f (min %6.2f max %6.2f)  "
      "cpu %6.1f ms/frame  peak %6.1f MB (max %6.1f)  out %5.0f KB/frame %6.1f MB  %s\n",
      label.c_str(), c.width, c.height, c.msaa, c.frames.c_str(), reps, s.fps, s.fps_min, s.fps_max,
      s.cpu_ms, s.peak_mb, s.peak_max_mb, s.png_kb, s.total_mb,
      (s.fps >= fps_target && s.peak_max_mb < peak_cap_mb) ? "meets target" : "BELOW TARGET");
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  int reps = 3;
  std::string frames = "0-239";
  std::string long_frames = "0-1199";
  std::string gl = "osmesa";
  unsigned encode_threads = 0;
  bool run_long = true;
  bool run_flocks = true, flocks_only = false;
  bool run_sets = true, sets_only = false;
  bool first_frame_only = false, ten_thousand = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--reps")
      reps = std::max(1, std::atoi(value().c_str()));
    else if (a == "--frames")
      frames = value();
    else if (a == "--long-frames")
      long_frames = value();
    else if (a == "--gl")
      gl = value();
    else if (a == "--encode-threads")
      encode_threads = static_cast<unsigned>(std::atoi(value().c_str()));
    else if (a == "--no-long")
      run_long = false;
    else if (a == "--flocks-only")
      flocks_only = true;
    else if (a == "--no-flocks")
      run_flocks = false;
    else if (a == "--sets-only")
      sets_only = true;
    else if (a == "--no-sets")
      run_sets = false;
    else if (a == "--first-frame-only")
      first_frame_only = true;
    else if (a == "--ten-thousand")
      ten_thousand = true;
    else {
      std::cerr << "usage: papilio_render_bench [--reps N] [--frames A-B] [--long-frames A-B] "
                   "[--gl osmesa|egl] [--encode-threads N] [--no-long] [--no-flocks|--flocks-only] "
                   "[--no-sets|--sets-only] [--first-frame-only [--ten-thousand]]\n";
      return 2;
    }
  }
  const char* lp = std::getenv("LP_NUM_THREADS");
  std::printf(
      "papilio_render_bench: default scene through clip::render_clip, gl %s, "
      "LP_NUM_THREADS=%s, encode threads %s, %ld cores; medians over %d runs, "
      "each in a fresh process\n",
      gl.c_str(), lp ? lp : "(unset)",
      encode_threads == 0 ? "one per core" : std::to_string(encode_threads).c_str(),
      sysconf(_SC_NPROCESSORS_ONLN), reps);
  std::fflush(stdout);
  try {
    if (first_frame_only) {
      // Issue 25: a farm task or a preview waits this long for its first
      // frame. The flock's whole 20 s clip is what its trims look at.
      Case one{1280, 720, 4, "0"};
      print_first_frame_row("one butterfly", one, reps, gl, encode_threads, 0.0);
      Case flock200 = one;
      flock200.flock = 200;
      print_first_frame_row("flock 200", flock200, reps, gl, encode_threads, 2.0);
      // From a flight cache of its whole 20 s clip: read, nothing flown.
      const fs::path cache = fs::temp_directory_path() /
                             ("papilio_render_bench_" + std::to_string(getpid()) + ".cache");
      const double cache_mib = make_cache(flock200, cache);
      std::printf(
          "flock 200 cache  20 s at 60 fps: %.1f MiB (target at most 50 MB = %.1f MiB): %s\n",
          cache_mib, 50e6 / (1 << 20),
          cache_mib * (1 << 20) <= 50e6 ? "meets target" : "ABOVE TARGET");
      Case cached = flock200;
      cached.cache_file = cache.string();
      print_first_frame_row("flock 200 cached", cached, reps, gl, encode_threads, 0.5);
      fs::remove(cache);
      if (ten_thousand) {
        Case flock10k = one;
        flock10k.flock = 10000;
        print_first_frame_row("flock 10000", flock10k, 1, gl, encode_threads, 20.0);
      }
      return 0;
    }
    if (run_sets || sets_only) {
      // Issue 23's sets: the shipped garden's worked scene (its 21 s path
      // planned through the set, then drawn at 60 fps: the first 4 s), and
      // a generated 1 M-triangle wall beside the paper's flight.
      Case garden{1280, 720, 4, "0-239"};
      garden.scene_file = PAPILIO_SOURCE_DIR "/docs/scenes/garden.toml";
      print_row("720p garden", garden, reps, measure(garden, reps, gl, encode_threads), 15.0,
                400.0);
      const fs::path wall = fs::temp_directory_path() /
                            ("papilio_render_bench_wall_" + std::to_string(getpid()) + ".glb");
      papilio::io::write_gltf(papilio::bench::dense_wall(1'000'000), wall,
                              papilio::io::GltfFormat::glb);
      Case million{1280, 720, 4, "0-59"};
      million.set_file = wall.string();
      million.set_offset_m = {2.0, -3.0, 0.0};  // x 0.5..3.5 m, clear of the flight
      // Planned-for memory: Embree's BVH, the set's mesh in GL and ours.
      print_row("720p 1M-tri set", million, 1, measure(million, 1, gl, encode_threads), 5.0,
                1500.0);
      fs::remove(wall);
    }
    if (sets_only) return 0;
    if (run_flocks) {
      // Issue 12's flocks, end to end: make and trim every member, fly and
      // bake them (20 s of physics for a 1201-frame clip is what a user
      // waits for), draw instanced, encode PNGs. A 10 s clip, all 601 frames.
      Case flock200{1280, 720, 4, "0-600"};
      flock200.flock = 200;
      flock200.duration_s = 10;
      print_row("720p flock 200", flock200, reps, measure(flock200, reps, gl, encode_threads), 15.0,
                1000.0);
      Case flock1000 = flock200;
      flock1000.flock = 1000;
      print_row("720p flock 1000", flock1000, reps, measure(flock1000, reps, gl, encode_threads),
                5.0, 2000.0);
    }
    if (flocks_only) return 0;
    const Case hd{1280, 720, 4, frames};
    print_row("720p", hd, reps, measure(hd, reps, gl, encode_threads), 20.0);
    // One H.264 video: the encoder on the second core while GL draws.
    const Case mp4{1280, 720, 4, frames, "clip.mp4"};
    // x264's lookahead and reference frames: about 75 MB over the PNG path.
    print_row("720p MP4", mp4, reps, measure(mp4, reps, gl, encode_threads), 20.0, 250.0);
    // Multi-layer EXR frames with every pass, encoded on the frame pool.
    const Case exr{1280, 720, 4, frames, "frame_####.exr", true};
    print_row("720p EXR all", exr, reps, measure(exr, reps, gl, encode_threads), 10.0, 400.0);
    const Case full_hd{1920, 1080, 4, frames};
    print_row("1080p", full_hd, reps, measure(full_hd, reps, gl, encode_threads), 10.0);
    if (run_long) {
      // The whole clip: peak memory must not grow with the clip's length.
      const Case whole{1280, 720, 4, long_frames};
      print_row("720p long clip", whole, 1, measure(whole, 1, gl, encode_threads), 20.0);
      const Case whole_mp4{1280, 720, 4, long_frames, "clip.mp4"};
      print_row("720p MP4 long", whole_mp4, 1, measure(whole_mp4, 1, gl, encode_threads), 20.0,
                250.0);
    }
  } catch (const std::exception& e) {
    std::cerr << "papilio_render_bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
