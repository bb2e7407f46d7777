#include "world/solid_world.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

#include "base/environment_error.h"
#include "base/input_error.h"
#include "world/triangle_distance.h"

namespace papilio::world {
namespace {

const char* embree_error_text(RTCError e) {
  switch (e) {
    case RTC_ERROR_OUT_OF_MEMORY:
      return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU:
      return "this CPU is not supported";
    case RTC_ERROR_INVALID_ARGUMENT:
      return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION:
      return "invalid operation";
    default:
      return "unknown error";
  }
}

// Skew, so that a ray runs along no edge or face of a modeller's axis-aligned box.
const std::array<glm::dvec3, 3> kInsideAxes = {glm::normalize(glm::dvec3(1.0, 0.0123, 0.0371)),
                                               glm::normalize(glm::dvec3(-0.0217, 1.0, 0.0131)),
                                               glm::normalize(glm::dvec3(0.0311, -0.0173, 1.0))};
// A ray crossing more surfaces than this is given up as not inside.
constexpr int kMaxCrossings = 100000;

struct QueryState {
  const std::vector<SolidMesh>* meshes = nullptr;
  glm::dvec3 p{0.0};
  double best_m = 0;
  glm::dvec3 best_point{0.0};
  int best_mesh = -1;
};

bool closest_point_callback(RTCPointQueryFunctionArguments* args) {
  auto* q = static_cast<QueryState*>(args->userPtr);
  const SolidMesh& m = (*q->meshes)[args->geomID];
  const std::size_t i = 3 * static_cast<std::size_t>(args->primID);
  const glm::dvec3 a(m.positions_m[m.indices[i]]), b(m.positions_m[m.indices[i + 1]]),
      c(m.positions_m[m.indices[i + 2]]);
  const glm::dvec3 on = closest_point_on_triangle(q->p, a, b, c);
  const double d = glm::length(on - q->p);
  if (!(d < q->best_m)) return false;
  q->best_m = d;
  q->best_point = on;
  q->best_mesh = static_cast<int>(args->geomID);
  args->query->radius = static_cast<float>(d);
  return true;  // the search radius shrank
}

}  // namespace

struct SolidWorld::Embree {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  ~Embree() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
  void check(const char* what) const {
    const RTCError e = rtcGetDeviceError(device);
    if (e != RTC_ERROR_NONE)
      throw EnvironmentError(std::string("Embree, ") + what + ": " + embree_error_text(e));
  }
};

SolidWorld::SolidWorld(std::vector<SolidMesh> meshes, double ground_height_m)
    : meshes_(std::move(meshes)), ground_height_m_(ground_height_m), embree_(new Embree) {
  for (const SolidMesh& m : meshes_) {
    if (m.indices.size() % 3 != 0)
      throw InputError("set mesh '" + m.name + "': " + std::to_string(m.indices.size()) +
                       " indices, not whole triangles");
    for (std::uint32_t i : m.indices)
      if (i >= m.positions_m.size())
        throw InputError("set mesh '" + m.name + "': index " + std::to_string(i) + " of " +
                         std::to_string(m.positions_m.size()) + " vertices");
    triangles_ += m.indices.size() / 3;
  }
  // Parity per node, not per mesh (inside_of): assimp splits a node's mesh
  // by material, and each piece alone is open.
  std::unordered_map<std::string, std::size_t> index_of;
  for (const SolidMesh& m : meshes_) {
    const auto [it, added] = index_of.try_emplace(m.name, node_names_.size());
    if (added) node_names_.push_back(m.name);
    node_of_mesh_.push_back(it->second);
  }
  embree_->device = rtcNewDevice(nullptr);
  if (!embree_->device)
    throw EnvironmentError(std::string("Embree: no device (") +
                           embree_error_text(rtcGetDeviceError(nullptr)) + ")");
  embree_->scene = rtcNewScene(embree_->device);
  rtcSetSceneBuildQuality(embree_->scene, RTC_BUILD_QUALITY_HIGH);
  for (std::size_t k = 0; k < meshes_.size(); ++k) {
    const SolidMesh& m = meshes_[k];
    RTCGeometry g = rtcNewGeometry(embree_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    // Embree reads vertices with 16-byte loads: its own buffers pad for that.
    auto* v = static_cast<float*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                std::max<std::size_t>(1, m.positions_m.size())));
    auto* ix = static_cast<std::uint32_t*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(std::uint32_t), m.indices.size() / 3));
    if (!v || !ix) {
      rtcReleaseGeometry(g);
      embree_->check("setting up a mesh");
      throw EnvironmentError("Embree, setting up a mesh: no buffer");
    }
    for (std::size_t i = 0; i < m.positions_m.size(); ++i) {
      v[3 * i] = m.positions_m[i].x;
      v[3 * i + 1] = m.positions_m[i].y;
      v[3 * i + 2] = m.positions_m[i].z;
    }
    std::copy(m.indices.begin(), m.indices.end(), ix);
    rtcCommitGeometry(g);
    rtcAttachGeometryByID(embree_->scene, g, static_cast<unsigned>(k));
    rtcReleaseGeometry(g);
  }
  rtcCommitScene(embree_->scene);
  embree_->check("building the set's BVH");
}

SolidWorld::~SolidWorld() = default;

NearestSurface SolidWorld::nearest(const glm::dvec3& p, double within_m) const {
  NearestSurface n;
  const double above_ground = p.y - ground_height_m_;
  if (std::abs(above_ground) <= within_m) {
    n.distance_m = std::abs(above_ground);
    n.point_m = {p.x, ground_height_m_, p.z};
    n.name = "ground";
  }
  if (meshes_.empty()) return n;
  QueryState q;
  q.meshes = &meshes_;
  q.p = p;
  q.best_m = std::min(within_m, n.distance_m);
  RTCPointQuery query;
  query.x = static_cast<float>(p.x);
  query.y = static_cast<float>(p.y);
  query.z = static_cast<float>(p.z);
  // Embree's bounds are in float: widen a little so no triangle at the edge is skipped.
  query.radius = static_cast<float>(std::min(q.best_m * 1.0001 + 1e-6, 1e30));
  query.time = 0;
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(embree_->scene, &query, &context, closest_point_callback, &q);
  if (q.best_mesh >= 0 && q.best_m < n.distance_m) {
    n.distance_m = q.best_m;
    n.point_m = q.best_point;
    n.name = meshes_[static_cast<std::size_t>(q.best_mesh)].name;
  }
  return n;
}

namespace {

RTCRayHit ray_hit(const glm::dvec3& p, const glm::dvec3& dir, float tnear, float tfar) {
  RTCRayHit rh;
  rh.ray.org_x = static_cast<float>(p.x);
  rh.ray.org_y = static_cast<float>(p.y);
  rh.ray.org_z = static_cast<float>(p.z);
  rh.ray.dir_x = static_cast<float>(dir.x);
  rh.ray.dir_y = static_cast<float>(dir.y);
  rh.ray.dir_z = static_cast<float>(dir.z);
  rh.ray.tnear = tnear;
  rh.ray.tfar = tfar;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.flags = 0;
  rh.ray.time = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return rh;
}

}  // namespace

std::optional<double> SolidWorld::set_above_m(const glm::dvec3& p, double up_to_m) const {
  if (meshes_.empty()) return std::nullopt;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh = ray_hit(p, {0.0, 1.0, 0.0}, 0.0f, static_cast<float>(up_to_m));
  rtcIntersect1(embree_->scene, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  return rh.ray.tfar;
}

std::string SolidWorld::inside_of(const glm::dvec3& p) const {
  if (p.y < ground_height_m_) return "ground";
  if (meshes_.empty()) return "";
  const std::vector<std::size_t>& node_of = node_of_mesh_;
  const std::vector<std::string>& nodes = node_names_;
  std::vector<char> odd_every_way(nodes.size(), 1);
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  for (const glm::dvec3& axis : kInsideAxes)
    for (const double sign : {1.0, -1.0}) {
      std::vector<char> odd(nodes.size(), 0);
      bool ended = false;
      const glm::dvec3 dir = axis * sign;
      float from = 0;
      for (int crossings = 0; crossings < kMaxCrossings; ++crossings) {
        RTCRayHit rh = ray_hit(p, dir, from, std::numeric_limits<float>::infinity());
        rtcIntersect1(embree_->scene, &context, &rh);
        if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) {
          ended = true;
          break;
        }
        odd[node_of[rh.hit.geomID]] ^= 1;
        // On past this crossing, by a step float can tell at that distance.
        from = std::nextafter(rh.ray.tfar, std::numeric_limits<float>::infinity()) +
               1e-6f * std::max(1.0f, rh.ray.tfar);
      }
      if (!ended) return "";  // a ray that crosses too much: not inside, as said
      for (std::size_t k = 0; k < nodes.size(); ++k) odd_every_way[k] &= odd[k];
    }
  for (std::size_t k = 0; k < nodes.size(); ++k)
    if (odd_every_way[k]) return nodes[k];
  return "";
}

bool SolidWorld::inside(const glm::dvec3& p) const { return !inside_of(p).empty(); }

}  // namespace papilio::world
