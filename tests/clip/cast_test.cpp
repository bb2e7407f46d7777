// The cast's set-up: how far each member reaches, from its own model and
// wings, for keeping it clear of the set (plan/clearance.h).
#include "clip/cast.h"

#include <gtest/gtest.h>

#include "clip/flight.h"
#include "io/export/gltf_writer.h"
#include "io/model/model_import.h"
#include "io/scene/scene_file.h"
#include "support/model_test_util.h"

namespace papilio::clip {
namespace {

TEST(Cast, EachMemberReachesAsItsOwnModelAndWingsDo) {
  const auto dir = test::scratch_dir("cast");
  // The bundled butterfly at twice its size, as an instance's own model.
  scene::Model big = io::load_model(test::butterfly_asset());
  for (scene::ModelNode& n : big.nodes) n.local_transform[3] *= glm::vec4(2, 2, 2, 1);
  for (scene::Mesh& m : big.meshes)
    for (scene::Vertex& v : m.vertices) v.position *= 2.0f;
  io::write_gltf(big, dir / "big.glb", io::GltfFormat::glb);
  io::SceneConfig scene = io::parse_scene(
      "[[path.waypoint]]\nposition_m = [0.0, 0.0, 3.0]\n"
      "[[butterfly_instance]]\nname = \"small\"\npath = \"scene\"\n"
      "[[butterfly_instance]]\nname = \"big\"\npath = \"scene\"\nstart_m = [1, 0, 0]\n"
      "model_file = \"big.glb\"\n"
      "[[butterfly_instance]]\nname = \"long\"\npath = \"scene\"\nstart_m = [-1, 0, 0]\n"
      "wing_length_m = 0.08\n",
      "test.toml");
  scene.source_dir = dir.string();
  const CastSetup s = set_up_cast(scene);
  ASSERT_EQ(s.reach_m.size(), 3u);
  const BoundModel own = load_bound_model(scene);
  EXPECT_DOUBLE_EQ(s.reach_m[0], butterfly_reach_m(own, scene.flight));
  EXPECT_GT(s.reach_m[1], s.reach_m[0]);          // the big model's hinges and body
  EXPECT_GT(s.reach_m[2], s.reach_m[0] + 0.025);  // 3 cm longer wings
}

}  // namespace
}  // namespace papilio::clip
