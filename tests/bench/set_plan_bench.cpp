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
#include "io/export/gltf_writer.h"
#include "io/scene/scene_file.h"
#include "plan/path.h"

namespace fs = std::filesystem;
using papilio::plan::Waypoint;

namespace {

// A box's 8 corners and 12 triangles, appended to `mesh`.
void add_box(papilio::scene::Mesh& mesh, glm::vec3 lo, glm::vec3 hi) {
  const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
  for (int k = 0; k < 8; ++k) {
    papilio::scene::Vertex v;
    v.position = {k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z};
    mesh.vertices.push_back(v);
  }
  for (std::uint32_t i : {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                          2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5})
    mesh.indices.push_back(base + i);
}

void add_node(papilio::scene::Model& model, const std::string& name, papilio::scene::Mesh mesh) {
  mesh.name = name;
  model.meshes.push_back(std::move(mesh));
  papilio::scene::ModelNode node;
  node.name = name;
  node.meshes = {static_cast<int>(model.meshes.size()) - 1};
  model.nodes.push_back(node);
}

papilio::scene::Model empty_model() {
  papilio::scene::Model m;
  papilio::scene::Material material;
  material.name = "set";
  m.materials.push_back(material);
  return m;
}

// A garden's worth of obstacles along a 40 m winding path: posts (stems)
// and low walls (beds), seeded, none within 0.5 m of a waypoint.
papilio::scene::Model garden(const std::vector<glm::dvec3>& waypoints) {
  papilio::scene::Model m = empty_model();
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
      add_box(mesh, at - glm::vec3(0.02f, 0, 0.02f), at + glm::vec3(0.02f, 1.6f, 0.02f));
      add_node(m, "stem_" + std::to_string(++posts), std::move(mesh));
    } else {
      add_box(mesh, at - glm::vec3(0.6f, 0, 0.05f), at + glm::vec3(0.6f, 0.5f, 0.05f));
      add_node(m, "bed_" + std::to_string(++walls), std::move(mesh));
    }
  }
  return m;
}

// One wall of `triangles` across the path: a grid of quads, 3 m wide and 2 m
// tall, standing on the ground at z = 4.
papilio::scene::Model dense_wall(std::size_t triangles) {
  papilio::scene::Model m = empty_model();
  papilio::scene::Mesh mesh;
  const auto columns = static_cast<std::uint32_t>(std::sqrt(triangles / 2.0 * 1.5));
  const auto rows = static_cast<std::uint32_t>(triangles / 2 / columns);
  for (std::uint32_t r = 0; r <= rows; ++r)
    for (std::uint32_t c = 0; c <= columns; ++c) {
      papilio::scene::Vertex v;
      v.position = {-1.5f + 3.0f * static_cast<float>(c) / static_cast<float>(columns),
                    -1.0f + 2.0f * static_cast<float>(r) / static_cast<float>(rows), 4.0f};
      v.normal = {0, 0, -1};
      mesh.vertices.push_back(v);
    }
  for (std::uint32_t r = 0; r < rows; ++r)
    for (std::uint32_t c = 0; c < columns; ++c) {
      const std::uint32_t a = r * (columns + 1) + c, b = a + 1, d = a + columns + 1, e = d + 1;
      for (std::uint32_t i : {a, b, d, b, e, d}) mesh.indices.push_back(i);
    }
  add_node(m, "wall", std::move(mesh));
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
  cases.push_back({"1 M triangles", dense_wall(1'000'000), {{0.0, 0.0, 8.0}}, 5.0});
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
