// Planning round a set, end to end: clip::plan_scene_flight on generated
// sets written as GLB, so each run reads the file through the model reader,
// places it, makes it solid (Embree's BVH), checks the waypoints, routes the
// legs that need it, plans, and checks every RK4 step of the flight.
//
//   build/tests/bench/papilio_set_plan_bench [--reps N]
//
// Targets (issue "A world to fly in"): a garden's 20 s path in under 2 s; a
// 1 M-triangle set in under 5 s. Prints wall seconds (median of N, min, max)
// and the process's peak resident memory.
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "clip/flight.h"
#include "generated_sets.h"
#include "io/export/gltf_writer.h"
#include "io/scene/scene_file.h"
#include "plan/path.h"

namespace fs = std::filesystem;
using papilio::plan::Waypoint;

namespace {

// A garden's worth of obstacles along a 40 m winding path: posts (stems)
// and low walls (beds), seeded, none within 0.5 m of a waypoint.
papilio::scene::Model garden(const std::vector<glm::dvec3>& waypoints) {
  papilio::scene::Model m = papilio::bench::empty_model();
  std::mt19937 random(11);
  std::uniform_real_distribution<float> x(-4, 4), z(1, 40);
  int posts = 0, walls = 0;
  while (posts + walls < 72) {
    const glm::vec3 at(x(random), -1.0f, z(random));
    bool near = false;
    for (const glm::dvec3& w : waypoints)
      near = near || glm::length(glm::dvec2(w.x - at.x, w.z - at.z)) < 0.8;
    if (near) continue;
    papilio::scene::Mesh mesh;
    if (posts < 60) {
      papilio::bench::add_box(mesh, at - glm::vec3(0.02f, 0, 0.02f),
                              at + glm::vec3(0.02f, 1.6f, 0.02f));
      papilio::bench::add_node(m, "stem_" + std::to_string(++posts), std::move(mesh));
    } else {
      papilio::bench::add_box(mesh, at - glm::vec3(0.6f, 0, 0.05f),
                              at + glm::vec3(0.6f, 0.5f, 0.05f));
      papilio::bench::add_node(m, "bed_" + std::to_string(++walls), std::move(mesh));
    }
  }
  return m;
}

struct Case {
  std::string name;
  papilio::scene::Model set;
  std::vector<glm::dvec3> waypoints;
  double target_s;
};

double peak_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

}  // namespace

int main(int argc, char** argv) {
  int reps = 3;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--reps") == 0 && i + 1 < argc) {
      reps = std::max(1, std::atoi(argv[++i]));
    } else {
      std::fprintf(stderr, "usage: papilio_set_plan_bench [--reps N]\n");
      return 2;
    }
  }
  const fs::path dir =
      fs::temp_directory_path() / ("papilio_set_bench_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::vector<glm::dvec3> winding = {{1.5, 0.0, 6.0},    {-1.5, 0.3, 12.0}, {1.0, 0.0, 18.0},
                                           {-1.0, -0.2, 24.0}, {1.5, 0.0, 30.0},  {0.0, 0.2, 36.0},
                                           {0.0, 0.0, 40.0}};
  std::vector<Case> cases;
  cases.push_back({"garden, 40 m (~20 s)", garden(winding), winding, 2.0});
  cases.push_back({"1 M triangles", papilio::bench::dense_wall(1'000'000), {{0.0, 0.0, 8.0}}, 5.0});
  std::printf("papilio_set_plan_bench: clip::plan_scene_flight end to end, median of %d\n", reps);
  for (Case& c : cases) {
    const fs::path file = dir / "set.glb";
    papilio::io::write_gltf(c.set, file, papilio::io::GltfFormat::glb);
    papilio::io::SceneConfig scene = papilio::io::load_scene(std::nullopt);
    scene.frame.environment.ground_height_m = -1.0f;
    scene.set.file = file.string();
    papilio::plan::PathSpec path;
    path.source = c.name;
    for (const glm::dvec3& p : c.waypoints) {
      Waypoint w;
      w.position_m = p;
      path.waypoints.push_back(w);
    }
    scene.path = path;
    std::vector<double> seconds;
    papilio::clip::PlannedFlight last;
    for (int r = 0; r < reps; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      last = papilio::clip::plan_scene_flight(scene, nullptr, true);
      seconds.push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(seconds.begin(), seconds.end());
    std::size_t triangles = 0;
    for (const auto& mesh : c.set.meshes) triangles += mesh.indices.size() / 3;
    std::printf(
        "%-22s %8zu triangles  %5.1f s flight  %2d legs routed  route %6.2f m (straight %6.2f)"
        "  %6.3f s (min %6.3f max %6.3f)  peak %6.1f MiB  %s\n",
        c.name.c_str(), triangles, last.plan.schedule.end_s, last.route.legs_routed,
        last.route.route_length_m, last.route.straight_length_m, seconds[seconds.size() / 2],
        seconds.front(), seconds.back(), peak_mib(),
        seconds[seconds.size() / 2] < c.target_s ? "meets target" : "BELOW TARGET");
  }
  fs::remove_all(dir);
  return 0;
}
