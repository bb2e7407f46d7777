// Each camera's framing over the whole default clip (every 10th frame of the
// paper's 20 s at 60 fps, 1280x720), from the camera matrices and the asset's
// own wingspan (its wing meshes, level): where the body centre lands and how
// much of the frame width the wingspan covers at the body's distance.
#include <cmath>

#include <gtest/gtest.h>

#include "anim/bake.h"
#include "io/model/model_binding.h"
#include "io/model/model_import.h"
#include "physics/params.h"
#include "scene/camera_rig.h"
#include "scene/model_span.h"

namespace papilio::scene {
namespace {

constexpr double kAspect = 1280.0 / 720.0;
constexpr int kEveryNthFrame = 10;

struct Clip {
  anim::Track track;
  double span_m = 0;
  double period_s = 0;
};

const Clip& default_clip() {
  static const Clip clip = [] {
    Clip c;
    const physics::FlightModel m = physics::make_flight_model(physics::paper_defaults());
    c.track = anim::bake_track(m, anim::BakeOptions{});
    const char* asset = PAPILIO_SOURCE_DIR "/assets/butterfly.glb";
    const Model model = io::load_model(asset);
    c.span_m =
        wingspan_m(model, io::bind_model_nodes(model, "body", "wing_left", "wing_right", asset));
    c.period_s = 1.0 / m.params.stroke.frequency_hz;
    return c;
  }();
  return clip;
}

struct Framing {
  glm::dvec2 body_ndc{0.0};  // the body centre in normalized device coordinates
  double span_fraction = 0;  // the wingspan across the view at the body's depth / frame width
  double face_cosine = 0;    // |cos| between the view ray and the level wings' normal
};

Framing framing(const CameraSettings& s, const anim::Pose& pose, const Clip& clip) {
  const CameraView v = camera_view(s, pose, clip.period_s, kAspect);
  const glm::dmat4 view(v.view), projection(v.projection);
  const glm::dvec3 body = pose.body_position_m;
  auto ndc = [&](const glm::dvec3& p) {
    const glm::dvec4 c = projection * view * glm::dvec4(p, 1.0);
    return glm::dvec2(c.x / c.w, c.y / c.w);
  };
  // The camera's right axis in world space: the first row of the view rotation.
  const glm::dvec3 right(view[0][0], view[1][0], view[2][0]);
  Framing f;
  f.body_ndc = ndc(body);
  const double half = 0.5 * clip.span_m;
  f.span_fraction = 0.5 * (ndc(body + half * right).x - ndc(body - half * right).x);
  // The level wings' plane tilts with the body's pitch about its left axis.
  const double c = std::cos(pose.body_heading_rad), sn = std::sin(pose.body_heading_rad);
  const glm::dvec3 left(c, 0, -sn), forward(sn, 0, c);
  const glm::dvec3 normal =
      std::cos(pose.body_pitch_rad) * glm::dvec3(0, 1, 0) - std::sin(pose.body_pitch_rad) * forward;
  (void)left;
  f.face_cosine = std::abs(glm::dot(glm::normalize(body - glm::dvec3(v.position_m)), normal));
  return f;
}

template <typename Check>
void over_the_clip(const CameraSettings& s, Check check) {
  const Clip& clip = default_clip();
  ASSERT_GT(clip.track.poses.size(), 1000u);
  for (std::size_t i = 0; i < clip.track.poses.size(); i += kEveryNthFrame)
    check(framing(s, clip.track.poses[i], clip), static_cast<std::int64_t>(i));
}

TEST(CameraFraming, FollowHoldsTheWingspanAtAThirdOfTheFrameWidth) {
  CameraSettings s;
  s.subject_span_m = default_clip().span_m;
  double lo = 1, hi = 0;
  over_the_clip(s, [&](const Framing& f, std::int64_t frame) {
    lo = std::min(lo, f.span_fraction);
    hi = std::max(hi, f.span_fraction);
    EXPECT_GE(f.span_fraction, 0.25) << "frame " << frame;  // the 25-40 %
    EXPECT_LE(f.span_fraction, 0.40) << "frame " << frame;
    EXPECT_LT(glm::length(f.body_ndc), 0.5) << "frame " << frame;  // near the centre
  });
  std::cout << "follow: wingspan " << 100 * lo << "-" << 100 * hi << " % of the width\n";
}

TEST(CameraFraming, SideShowsTheWingsFacesAtAtLeastEightPercent) {
  CameraSettings s;
  s.mode = CameraMode::side;
  s.subject_span_m = default_clip().span_m;
  double lo = 1, least_face = 1;
  over_the_clip(s, [&](const Framing& f, std::int64_t frame) {
    lo = std::min(lo, f.span_fraction);
    least_face = std::min(least_face, f.face_cosine);
    EXPECT_GE(f.span_fraction, 0.08) << "frame " << frame;
    // Not edge-on: the view ray meets the level wings at 15° or more.
    EXPECT_GE(f.face_cosine, std::sin(15 * 3.141592653589793 / 180)) << "frame " << frame;
    EXPECT_LT(glm::length(f.body_ndc), 0.5) << "frame " << frame;
  });
  std::cout << "side: wingspan at least " << 100 * lo << " % of the width; view ray at least "
            << std::asin(least_face) * 180 / 3.141592653589793 << "° off the wings' plane\n";
}

TEST(CameraFraming, FixedWithHoldKeepsTheBodyInTheMiddleThirdAtItsSize) {
  CameraSettings s;
  s.mode = CameraMode::fixed;
  s.subject_span_m = default_clip().span_m;
  s.hold_screen_fraction = 0.25;
  over_the_clip(s, [&](const Framing& f, std::int64_t frame) {
    EXPECT_LT(std::abs(f.body_ndc.x), 1.0 / 3.0) << "frame " << frame;  // middle third
    EXPECT_LT(std::abs(f.body_ndc.y), 1.0 / 3.0) << "frame " << frame;
    EXPECT_NEAR(f.span_fraction, 0.25, 0.005) << "frame " << frame;
  });
}

TEST(CameraFraming, StaticNeverMovesAndOrbitCirclesAtItsRadius) {
  const Clip& clip = default_clip();
  CameraSettings s;
  s.mode = CameraMode::static_;
  const CameraView first = camera_view(s, clip.track.poses.front(), clip.period_s, kAspect);
  const CameraView last = camera_view(s, clip.track.poses.back(), clip.period_s, kAspect);
  EXPECT_EQ(first.view, last.view);
  s.mode = CameraMode::orbit;
  for (std::size_t i = 0; i < clip.track.poses.size(); i += kEveryNthFrame) {
    const anim::Pose& p = clip.track.poses[i];
    const CameraView v = camera_view(s, p, clip.period_s, kAspect);
    const glm::dvec3 target = tracked_point_m(p, 0.0, clip.period_s);
    EXPECT_NEAR(glm::length(glm::dvec3(v.position_m) - target), s.orbit_radius_m, 1e-4) << i;
  }
  // Half a period apart, it stands on the other side.
  const std::size_t half = static_cast<std::size_t>(std::lround(0.5 * s.orbit_period_s * 60));
  const auto side = [&](std::size_t i) {
    const anim::Pose& p = clip.track.poses[i];
    return glm::dvec3(camera_view(s, p, clip.period_s, kAspect).position_m) -
           tracked_point_m(p, 0.0, clip.period_s);
  };
  EXPECT_LT(glm::dot(side(0), side(half)), 0.0);
}

}  // namespace
}  // namespace papilio::scene
