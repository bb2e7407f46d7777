// OpenEXR's lossless codecs on a 720p frame with every pass: how long each
// takes to encode, how big the file is, and the frame rate an all-passes
// `papilio render --output f_####.exr` would reach with it on this
// machine's cores (docs/performance.md#exr-codecs). Not a test: it prints
// figures and is never run by ctest.
//
// One real frame (the default scene's frame 120, rendered once through
// clip::render_clip) is read back with OpenEXR and encoded again, over
// and over, by 1 and by N threads at once (each thread its own frames, as
// the encode pool does), in memory: no disk in the figure. The float
// channels (Z, CryptoObject) stay float and the half ones half, as papilio
// writes them; each codec's file is read back once and must equal the frame
// bit for bit.
//
// The render side is measured too, end to end through clip::render_clip
// with ZIP (what `papilio render` does today, N encode threads): the
// process's CPU time over a run of F frames, less that of a run of 1 frame
// (so the setup cancels out; both after a first run that takes the
// process's one-time costs), divided by F - 1. Of that CPU a frame, what is
// not ZIP's own encode CPU (measured here, N threads at once) is the
// renderer's, R (llvmpipe's threads, the GL thread, readback, the writes).
// Every thread is CPU-bound and they share the N cores, so a codec whose
// encode costs E CPU seconds a frame gives at most
//     fps = N / (R + E).
// The ZIP run's measured fps against its own prediction shows how close the
// cores come to that bound. (The GL thread's own CPU, some 20 ms a frame,
// binds nothing: llvmpipe's threads do the drawing.) Each figure comes with
// the share of the cores the bench had: well under 1, another process took
// the rest.
//
// Run:  build/tests/bench/papilio_exr_encode_bench [--reps N] [--frames-per-rep N]
//           [--render-frames F] [--codecs zip,piz,rle,zips,none,dwaa]

#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "clip/render_clip.h"
#include "io/exr/exr_encoder.h"
#include "io/scene/scene_file.h"
#include "support/read_exr.h"

namespace {

namespace fs = std::filesystem;
using papilio::io::ExrCompression;

struct Cost {
  double wall = 0, process_cpu = 0;  // seconds
};

double seconds(const timeval& t) {
  return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
}

double usage(int who) {
  rusage u{};
  getrusage(who, &u);
  return seconds(u.ru_utime) + seconds(u.ru_stime);
}

double thread_cpu() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// All passes at 1280x720, 4x MSAA, as docs/performance.md's EXR row; ZIP
// (the scene's default) and one encode thread a core.
Cost render_frames(const fs::path& dir, const std::string& frames) {
  papilio::clip::RenderOptions job;
  job.scene = papilio::io::load_scene(std::nullopt);
  job.scene.render.width_px = 1280;
  job.scene.render.height_px = 720;
  job.scene.render.msaa = 4;
  job.scene.render.output = (dir / "f_####.exr").string();
  job.scene.render.passes = papilio::io::RenderPasses{
      .beauty = true, .depth = true, .motion = true, .cryptomatte = true, .given = true};
  job.frames = frames;
  job.quiet = true;
  fs::create_directories(dir);
  const double cpu0 = usage(RUSAGE_SELF);
  const auto start = std::chrono::steady_clock::now();
  papilio::clip::render_clip(job);
  Cost c;
  c.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  c.process_cpu = usage(RUSAGE_SELF) - cpu0;
  return c;
}

// The 1-minute load average: a busy machine's figures are not comparable.
std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string first;
  in >> first;
  return first.empty() ? "?" : first;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Rep {
  double wall_per_frame = 0;  // seconds from start to the last thread's end, / frames a thread
  double cpu_per_frame = 0;   // the threads' CPU seconds, / all their frames
};

// `threads` threads at once, each encoding `per_thread` frames.
Rep encode_rep(const papilio::io::ExrFrame& frame, ExrCompression compression, unsigned threads,
               int per_thread, std::size_t& bytes) {
  std::vector<std::size_t> sizes(threads);
  std::vector<double> cpu(threads);
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      const double c0 = thread_cpu();
      for (int k = 0; k < per_thread; ++k)
        sizes[t] = papilio::io::encode_exr(frame, compression).size();
      cpu[t] = thread_cpu() - c0;
    });
  for (std::thread& th : pool) th.join();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  bytes = sizes[0];
  double all = 0;
  for (const double c : cpu) all += c;
  return {s / per_thread, all / (threads * per_thread)};
}

// The codec's file read back by OpenEXR equals the frame bit for bit.
bool lossless(const papilio::io::ExrFrame& frame, ExrCompression compression,
              const papilio::testing::ExrContents& original, const fs::path& dir) {
  const std::vector<std::uint8_t> bytes = papilio::io::encode_exr(frame, compression);
  const fs::path file =
      dir / (std::string("check_") + papilio::io::exr_compression_name(compression) + ".exr");
  std::ofstream(file, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
  const papilio::testing::ExrContents back = papilio::testing::read_exr(file);
  fs::remove(file);
  if (back.channels.size() != original.channels.size()) return false;
  for (const auto& [name, values] : original.channels) {
    const auto it = back.channels.find(name);
    if (it == back.channels.end() || it->second.size() != values.size() ||
        back.full_float.at(name) != original.full_float.at(name) ||
        std::memcmp(it->second.data(), values.data(), values.size() * sizeof(float)) != 0)
      return false;
  }
  return true;
}

bool parse_codecs(const std::string& list, std::vector<ExrCompression>& out) {
  out.clear();
  std::stringstream in(list);
  std::string name;
  while (std::getline(in, name, ',')) {
    bool found = false;
    for (const ExrCompression c : {ExrCompression::zip, ExrCompression::dwaa, ExrCompression::piz,
                                   ExrCompression::rle, ExrCompression::zips, ExrCompression::none})
      if (name == papilio::io::exr_compression_name(c)) {
        out.push_back(c);
        found = true;
      }
    if (!found) return false;
  }
  return !out.empty();
}

}  // namespace

int main(int argc, char** argv) {
  int reps = 5;
  int per_rep = 10;
  int render_frames_count = 40;
  std::vector<ExrCompression> codecs = {ExrCompression::zip, ExrCompression::piz,
                                        ExrCompression::rle, ExrCompression::zips,
                                        ExrCompression::none};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--reps" || a == "--frames-per-rep" || a == "--render-frames") && i + 1 < argc) {
      const int n = std::max(1, std::atoi(argv[++i]));
      (a == "--reps" ? reps : a == "--frames-per-rep" ? per_rep : render_frames_count) = n;
    } else if (a == "--codecs" && i + 1 < argc && parse_codecs(argv[++i], codecs)) {
    } else {
      std::cerr << "usage: papilio_exr_encode_bench [--reps N] [--frames-per-rep N] "
                   "[--render-frames F] [--codecs zip,piz,rle,zips,none,dwaa]\n";
      return 2;
    }
  }
  render_frames_count = std::max(2, render_frames_count);
  const fs::path dir =
      fs::temp_directory_path() / ("papilio_exr_bench_" + std::to_string(getpid()));
  try {
    fs::remove_all(dir);
    fs::create_directories(dir);
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    const std::string load_at_start = load_average();

    // The render side: a first run of frame 120 (the frame to encode; the
    // process's first GL context and its one-time costs), then frame 120
    // alone again and F frames from it on.
    render_frames(dir / "first", "120");
    const Cost one = render_frames(dir / "one", "120");
    const Cost many =
        render_frames(dir / "many", "120-" + std::to_string(120 + render_frames_count - 1));
    const double extra = render_frames_count - 1;
    const double e2e_cpu = (many.process_cpu - one.process_cpu) / extra;
    const double zip_fps_measured = extra / (many.wall - one.wall);

    const papilio::testing::ExrContents c =
        papilio::testing::read_exr(dir / "first" / "f_0120.exr");
    fs::remove_all(dir / "one");
    fs::remove_all(dir / "many");
    papilio::io::ExrFrame frame;
    frame.width = c.width;
    frame.height = c.height;
    std::size_t raw_bytes = 0;
    for (const auto& [name, values] : c.channels) {
      const bool full = c.full_float.at(name);
      frame.channels.push_back({name, full, values.data(), 1});
      raw_bytes += values.size() * (full ? 4 : 2);
    }
    std::printf(
        "papilio_exr_encode_bench: one 1280x720 frame with every pass (%zu channels, "
        "%.1f MB of pixels), in memory; medians over %d runs of %d frames a thread; "
        "%u cores, load average %s at the start\n",
        frame.channels.size(), raw_bytes / 1e6, reps, per_rep, cores, load_at_start.c_str());
    // The share of the cores the bench had (its CPU seconds over cores x
    // wall seconds): well under 1, another process took the rest and the
    // figures are not comparable.
    std::printf(
        "render end to end with ZIP, frames 120-%d less frame 120 alone: %.2f frames/s, "
        "%.1f ms CPU a frame; %.2f of the cores\n",
        120 + render_frames_count - 1, zip_fps_measured, 1e3 * e2e_cpu,
        (many.process_cpu - one.process_cpu) / (cores * (many.wall - one.wall)));
    std::fflush(stdout);

    struct Row {
      ExrCompression codec;
      double ms1, ms1_min, ms1_max, fps_n, cpu_n, share;
      std::size_t bytes;
      bool exact;
    };
    std::vector<Row> rows;
    for (const ExrCompression codec : codecs) {
      Row row{codec, 0, 0, 0, 0, 0, 0, 0, false};
      row.exact = lossless(frame, codec, c, dir);
      std::vector<double> ms1, fps_n, cpu_n, share;
      for (int r = 0; r < reps; ++r) {
        const Rep one_thread = encode_rep(frame, codec, 1, per_rep, row.bytes);
        ms1.push_back(1e3 * one_thread.wall_per_frame);
        const Rep n = encode_rep(frame, codec, cores, per_rep, row.bytes);
        fps_n.push_back(cores / n.wall_per_frame);
        cpu_n.push_back(n.cpu_per_frame);
        // The threads' CPU over the core seconds they could have had: one
        // core for the 1-thread rep, N for the other.
        share.push_back((one_thread.cpu_per_frame + cores * n.cpu_per_frame) /
                        (one_thread.wall_per_frame + cores * n.wall_per_frame));
      }
      row.ms1 = median(ms1);
      row.ms1_min = *std::min_element(ms1.begin(), ms1.end());
      row.ms1_max = *std::max_element(ms1.begin(), ms1.end());
      row.fps_n = median(fps_n);
      row.cpu_n = median(cpu_n);
      row.share = median(share);
      rows.push_back(row);
      std::printf(
          "%-4s encode, 1 thread: %6.1f ms a frame (min %6.1f max %6.1f); %u threads: "
          "%6.2f frames/s, %6.1f ms CPU a frame; %5.2f MB a file; %s; %.2f of the cores\n",
          papilio::io::exr_compression_name(codec), row.ms1, row.ms1_min, row.ms1_max, cores,
          row.fps_n, 1e3 * row.cpu_n, row.bytes / 1e6,
          row.exact ? "read back bit for bit" : "NOT LOSSLESS", row.share);
      std::fflush(stdout);
    }

    // ZIP's encode CPU, measured as the others (N threads at once), is
    // taken out of the end-to-end CPU a frame to leave the renderer's.
    double zip_cpu = 0;
    for (const Row& r : rows)
      if (r.codec == ExrCompression::zip) zip_cpu = r.cpu_n;
    if (zip_cpu == 0) {
      std::size_t bytes = 0;
      std::vector<double> cpu;
      for (int r = 0; r < reps; ++r)
        cpu.push_back(encode_rep(frame, ExrCompression::zip, cores, per_rep, bytes).cpu_per_frame);
      zip_cpu = median(cpu);
    }
    const double render_cpu = e2e_cpu - zip_cpu;
    auto predicted = [&](double encode_cpu) { return cores / (render_cpu + encode_cpu); };
    std::printf(
        "render side R = %.1f - %.1f (ZIP) = %.1f ms CPU a frame; fps end to end = %u / (R + E), "
        "E the codec's CPU a frame on %u threads; ZIP measured %.2f against %.2f predicted\n",
        1e3 * e2e_cpu, 1e3 * zip_cpu, 1e3 * render_cpu, cores, cores, zip_fps_measured,
        predicted(zip_cpu));
    std::printf("load average %s at the end\n", load_average().c_str());
    std::printf(
        "\n| codec | encode ms/frame (1 thread, median) | MB/frame | encode alone, %u threads "
        "(frames/s) | fps end to end |\n|---|---|---|---|---|\n",
        cores);
    for (const Row& r : rows)
      std::printf("| %s | %.1f | %.2f | %.2f | %.2f |\n",
                  papilio::io::exr_compression_name(r.codec), r.ms1, r.bytes / 1e6, r.fps_n,
                  predicted(r.cpu_n));
  } catch (const std::exception& e) {
    std::cerr << "papilio_exr_encode_bench: " << e.what() << "\n";
    fs::remove_all(dir);
    return 1;
  }
  fs::remove_all(dir);
  return 0;
}
