// The EXR encoder alone: how many 720p frames with every pass OpenEXR can
// write a second on this machine's cores, with no rendering at all. It is
// the ceiling of `papilio render --output f_####.exr` with every pass: the
// renderer's own cost only lowers it (docs/performance.md). Not a test: it
// prints figures and is never run by ctest.
//
// One real frame (the default scene's frame 120, rendered once through
// clip::render_clip) is read back with OpenEXR and encoded again, over
// and over, by 1 and by N threads at once (each thread its own frames, as
// the encode pool does), in memory: no disk in the figure.
//
// Run:  build/tests/bench/papilio_exr_encode_bench [--reps N] [--frames-per-rep N]

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "clip/render_clip.h"
#include "io/exr/exr_encoder.h"
#include "io/scene/scene_file.h"
#include "support/read_exr.h"

namespace {

namespace fs = std::filesystem;

fs::path render_one_frame(const fs::path& dir) {
  papilio::clip::RenderOptions job;
  job.scene = papilio::io::load_scene(std::nullopt);
  job.scene.render.width_px = 1280;
  job.scene.render.height_px = 720;
  job.scene.render.msaa = 4;
  job.scene.render.output = (dir / "f_####.exr").string();
  job.scene.render.passes = papilio::io::RenderPasses{
      .beauty = true, .depth = true, .motion = true, .cryptomatte = true, .given = true};
  job.frames = "120";
  job.quiet = true;
  papilio::clip::render_clip(job);
  return dir / "f_0120.exr";
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Frames a second with `threads` encoding `per_thread` frames each.
double encode_rate(const papilio::io::ExrFrame& frame, unsigned threads, int per_thread,
                   std::size_t& bytes) {
  std::vector<std::size_t> sizes(threads);
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      for (int k = 0; k < per_thread; ++k)
        sizes[t] = papilio::io::encode_exr(frame, papilio::io::ExrCompression::zip).size();
    });
  for (std::thread& th : pool) th.join();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  bytes = sizes[0];
  return threads * per_thread / s;
}

}  // namespace

int main(int argc, char** argv) {
  int reps = 5;
  int per_rep = 10;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--reps" || a == "--frames-per-rep") && i + 1 < argc) {
      (a == "--reps" ? reps : per_rep) = std::max(1, std::atoi(argv[++i]));
    } else {
      std::cerr << "usage: papilio_exr_encode_bench [--reps N] [--frames-per-rep N]\n";
      return 2;
    }
  }
  const fs::path dir =
      fs::temp_directory_path() / ("papilio_exr_bench_" + std::to_string(getpid()));
  try {
    fs::remove_all(dir);
    fs::create_directories(dir);
    const papilio::testing::ExrContents c = papilio::testing::read_exr(render_one_frame(dir));
    papilio::io::ExrFrame frame;
    frame.width = c.width;
    frame.height = c.height;
    std::size_t raw_bytes = 0;
    for (const auto& [name, values] : c.channels) {
      const bool full = c.full_float.at(name);
      frame.channels.push_back({name, full, values.data(), 1});
      raw_bytes += values.size() * (full ? 4 : 2);
    }
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    std::printf(
        "papilio_exr_encode_bench: one 1280x720 frame with every pass (%zu channels, "
        "%.1f MB of pixels), ZIP level 1, in memory; medians over %d runs of %d frames "
        "a thread\n",
        frame.channels.size(), raw_bytes / 1e6, reps, per_rep);
    for (unsigned threads : {1u, cores}) {
      std::vector<double> rates;
      std::size_t bytes = 0;
      for (int r = 0; r < reps; ++r) rates.push_back(encode_rate(frame, threads, per_rep, bytes));
      std::printf(
          "encode alone, %u thread%s: %6.2f frames/s (min %6.2f max %6.2f), "
          "%5.1f ms a frame a thread, %.2f MB a file\n",
          threads, threads == 1 ? " " : "s", median(rates),
          *std::min_element(rates.begin(), rates.end()),
          *std::max_element(rates.begin(), rates.end()), 1e3 * threads / median(rates),
          bytes / 1e6);
      std::fflush(stdout);
    }
  } catch (const std::exception& e) {
    std::cerr << "papilio_exr_encode_bench: " << e.what() << "\n";
    fs::remove_all(dir);
    return 1;
  }
  fs::remove_all(dir);
  return 0;
}
