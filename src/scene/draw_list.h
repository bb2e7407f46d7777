#pragma once
// One frame to draw, as plain data (DESIGN.md: Poses + camera + lights -> draw list).
// render/ turns this into pixels; it knows nothing of how the poses came about.

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "scene/meadow_plants.h"

namespace papilio::scene {

struct CameraView {
  glm::mat4 view{1.0f};        // world -> camera
  glm::mat4 projection{1.0f};  // camera -> clip (OpenGL convention, right-handed)
  glm::vec3 position_m{0.0f};
  float vertical_fov_rad = 0.6f;
  float near_m = 0.01f;
  float far_m = 200.0f;
};

struct SunLight {
  // World space, need not be unit. Low (27°) and behind the flight, so the
  // butterfly's shadow falls ahead of it, into the follow camera's view.
  glm::vec3 direction_to_sun{0.35f, 0.55f, -1.0f};
  glm::vec3 color_linear{1.0f, 0.97f, 0.9f};
  float intensity = 5.0f;  // the low sun gives the ground sin 27° of it
  float ambient = 0.35f;   // sky fill, multiplies the sky colour
};

// environment.style: where the butterfly flies. `none`: the sky alone, for a
// set (docs/set.md) that brings its own ground.
enum class EnvironmentStyle { checker, meadow, studio, none };

struct Environment {
  // meadow (grass, a sun in the sky, haze), studio (a grey seamless floor and
  // backdrop), checker (tiles that show motion, for reference and tests), or
  // none (the meadow's sky, no ground drawn).
  EnvironmentStyle style = EnvironmentStyle::meadow;
  std::uint32_t seed = 1;    // meadow: where its tufts and flowers grow
  bool transparent = false;  // no sky, no ground, straight alpha out
  bool shadows = true;       // the sun's shadow on the ground
  float exposure_ev = 0.0f;  // stops on the scene's radiance before the tone curve
  bool filmic = true;        // the filmic tone curve; false: scene-linear, clipped at 1
  glm::vec3 sky_zenith_linear{0.18f, 0.36f, 0.75f};
  glm::vec3 sky_horizon_linear{0.70f, 0.80f, 0.92f};
  glm::vec3 ground_linear_a{0.22f, 0.38f, 0.12f};  // ground checker colours
  glm::vec3 ground_linear_b{0.30f, 0.46f, 0.16f};
  float ground_height_m = -4.0f;  // y of the ground plane
  float ground_tile_m = 1.0f;     // checker size, shows motion
  // meadow: where no plant grows, as the set stands there (none: everywhere grows).
  std::shared_ptr<const BareCells> bare_cells;
};

// What a mesh is on the butterfly, for its shading: wings are thin scales
// over membrane (back-lit they glow, at grazing angles they sheen), the body
// is furred (its rim brightens).
enum class Surface { plain, wing, body };

// Which bound node a mesh hangs under, or the set's (its DrawItem::set_node):
// the object a compositor's matte picks.
enum class ModelPart { body, left_wing, right_wing, set };

struct DrawItem {
  int mesh = 0;  // index into Model::meshes
  glm::mat4 model_to_world{1.0f};
  Surface surface = Surface::plain;
  ModelPart part = ModelPart::body;
  // Multiplies the material's colour: a flock's butterflies differ a little.
  glm::vec3 tint{1.0f};
  int butterfly = 0;  // which of the cast's butterflies (scene/cast.h) it belongs to
  int set_node = -1;  // part == set: its node's index among the set's node names
};

struct Trail {
  std::vector<glm::vec3> points_m;  // polyline in world space; empty = none
  glm::vec4 color_linear{1.0f, 0.35f, 0.1f, 1.0f};
  float width_px = 2.0f;
};

// A light at infinity without a shadow: the studio's fill and rim.
struct DirectionalLight {
  glm::vec3 direction_to_light{0.0f, 1.0f, 0.0f};  // world space, unit
  glm::vec3 radiance_linear{0.0f};                 // colour * intensity; 0 = off
};

struct FrameDrawList {
  CameraView camera;
  SunLight sun;                                    // the key light: the one that casts shadows
  std::array<DirectionalLight, 2> extra_lights{};  // studio: fill, rim
  Environment environment;
  std::vector<DrawItem> items;
  Trail trail;
  glm::vec3 shadow_focus_m{0.0f};  // centre of the shadow map's coverage
  float shadow_radius_m = 3.0f;
  // A crowd (a flock): meshes a few pixels across are drawn as their far
  // stand-ins (render/model/instances.h). A lone butterfly keeps its whole mesh.
  bool far_stand_ins = false;
};

}  // namespace papilio::scene
