// Baking the run into frames.
#include "anim/bake.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>

#include <gtest/gtest.h>

#include "base/input_error.h"
#include "physics/simulation.h"

namespace papilio::anim {
namespace {

physics::FlightModel short_flight(double duration_s = 2.0) {
  physics::FlightParams p = physics::paper_defaults();
  p.simulation.duration_s = duration_s;
  return physics::make_flight_model(p);
}

TEST(Bake, FrameKShowsTimeKOverFpsExactly) {
  const auto m = short_flight();
  const Track t = bake_track(m, {.fps = 60});
  ASSERT_EQ(t.poses.size(), 121u);
  // 60 fps divides 12000 steps/s: frame k is step 200 k, bit for bit.
  const auto run = physics::record_flight(m, 200);
  for (std::size_t k = 0; k < t.poses.size(); ++k) {
    EXPECT_EQ(t.poses[k].t_s, static_cast<double>(k) / 60.0);
    EXPECT_EQ(t.poses[k].state.y_m, run[k].state.y_m) << k;
    EXPECT_EQ(t.poses[k].state.z_m, run[k].state.z_m) << k;
  }
}

TEST(Bake, OddFrameRatesSampleBetweenStepsWithoutLosingOrder) {
  // 7 fps falls between steps; a partial RK4 step reaches the exact time. Compare
  // with a run whose step is small enough to hit those times exactly (1/84000 s).
  const auto m = short_flight(1.0);
  const Track t = bake_track(m, {.fps = 7});
  physics::FlightParams fine = m.params;
  fine.simulation.time_step_s = 1.0 / 84000.0;
  const auto reference = physics::record_flight(physics::make_flight_model(fine), 12000);
  ASSERT_EQ(t.poses.size(), reference.size());
  for (std::size_t k = 0; k < t.poses.size(); ++k) {
    EXPECT_NEAR(t.poses[k].t_s, reference[k].t_s, 1e-12);
    // RK4 at h = 1/12000 s is accurate to far below a micrometre here.
    EXPECT_NEAR(t.poses[k].state.z_m, reference[k].state.z_m, 1e-7) << k;
    EXPECT_NEAR(t.poses[k].state.y_m, reference[k].state.y_m, 1e-7) << k;
  }
}

TEST(Bake, TimeScaleSlowsTheClip) {
  const auto m = short_flight();
  const Track t = bake_track(m, {.fps = 60, .time_scale = 4});
  EXPECT_EQ(t.poses.size(), 481u);
  EXPECT_DOUBLE_EQ(t.poses[4].t_s, 1.0 / 60.0);
}

TEST(Bake, PoseCarriesPositionPitchAndFlap) {
  const auto m = short_flight();
  const Track t = bake_track(m, {.fps = 120});
  const Pose& p = t.poses[3];  // t = 0.025 s: top of the upstroke
  EXPECT_EQ(p.body_position_m.x, 0.0);
  EXPECT_EQ(p.body_position_m.y, p.state.y_m);
  EXPECT_EQ(p.body_position_m.z, p.state.z_m);
  EXPECT_NEAR(p.wing_theta_rad, M_PI / 2, 1e-9);
  EXPECT_EQ(t.poses[1].body_pitch_rad, m.params.stroke.phi_up_rad);    // ω > 0
  EXPECT_EQ(t.poses[8].body_pitch_rad, m.params.stroke.phi_down_rad);  // t = 0.0667 s, ω < 0
}

TEST(Bake, PitchIsSharpByDefaultAndSmoothedOnlyWhenAsked) {
  const auto m = short_flight();
  // At the reversal t = 0.025 s the physics switches φ; a smoothed pitch lies between.
  EXPECT_NEAR(rendered_pitch_rad(m, 0.025, 0.01), 0.5 * m.params.stroke.phi_up_rad,
              0.05 * m.params.stroke.phi_up_rad);
  const double sharp = rendered_pitch_rad(m, 0.0249, 0.0);
  EXPECT_EQ(sharp, m.params.stroke.phi_up_rad);
}

TEST(Bake, PitchFollowsAScheduledFlightsPhiAndSmoothsAcrossItsReversals) {
  // A schedule's φ per half-stroke (the hover pair 99.6° / 80.4°, MODEL.md §8):
  // sharp, the pitch is the half-stroke's φ; smoothed over a whole stroke period
  // it is their mean, the hovering body's 90°.
  physics::FlightParams p = physics::paper_defaults();
  const physics::FlightModel m =
      physics::make_flight_model(p, physics::constant_schedule(p.stroke, 99.6, 80.4, 2.0));
  EXPECT_NEAR(rendered_pitch_rad(m, 0.30, 0.0), physics::deg_to_rad(99.6), 1e-12);  // upstroke
  EXPECT_NEAR(rendered_pitch_rad(m, 0.35, 0.0), physics::deg_to_rad(80.4), 1e-12);  // downstroke
  EXPECT_NEAR(rendered_pitch_rad(m, 0.30, 0.1), physics::deg_to_rad(90.0),
              physics::deg_to_rad(0.5));
}

TEST(Bake, MotionBlurSamplesSpanTheShutter) {
  const auto m = short_flight();
  // Frame 12 is t = 0.2 s, the start of an upstroke.
  const Track t = bake_track(m, {.fps = 60,
                                 .first_frame = 12,
                                 .last_frame = 14,
                                 .motion_blur_samples = 4,
                                 .shutter_fraction = 0.5});
  ASSERT_EQ(t.shutter_samples.size(), 3u);
  const auto& s = t.shutter_samples[0];
  ASSERT_EQ(s.size(), 4u);
  // Four samples at the centres of four equal slices of a half-frame shutter.
  const double centre = 12.0 / 60.0, half_open = 0.25 / 60.0, half_slice = 0.5 / 60.0 / 8;
  EXPECT_NEAR(s.front().t_s, centre - half_open + half_slice, 1e-12);
  EXPECT_NEAR(s.back().t_s, centre + half_open - half_slice, 1e-12);
  EXPECT_LT(s.front().wing_theta_rad, s.back().wing_theta_rad);  // upstroke: θ rises
}

TEST(Bake, BeatMeanRemovesTheBob) {
  const auto m = short_flight();
  const Track t = bake_track(m, {.fps = 60});
  // Over the last second the beat mean moves smoothly: its second differences in
  // y (the bob; the steady descent has none) are far smaller than the body's.
  auto curvature = [&](auto y_of) {
    double sum = 0;
    for (std::size_t k = 62; k < t.poses.size(); ++k)
      sum += std::abs(y_of(t.poses[k]) - 2 * y_of(t.poses[k - 1]) + y_of(t.poses[k - 2]));
    return sum;
  };
  const double body = curvature([](const Pose& p) { return p.body_position_m.y; });
  const double mean = curvature([](const Pose& p) { return p.beat_mean_position_m.y; });
  EXPECT_LT(mean, 0.2 * body);
  EXPECT_GT(t.poses.back().beat_mean_velocity_m_s.z, 0.5);
}

TEST(Bake, BadRatesArePreconditionsAndBadRangesInputErrors) {
  const auto m = short_flight();
  // render.fps and render.time_scale are checked where the scene is read; here they are a bug.
  try {
    bake_track(m, {.fps = 0});
    FAIL() << "no exception";
  } catch (const InputError&) {
    FAIL() << "a bad fps reaching bake_track is a precondition failure, not bad input";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).find("--"), std::string::npos) << "names a flag: " << e.what();
  }
  EXPECT_THROW(bake_track(m, {.fps = -1}), std::invalid_argument);
  EXPECT_THROW(bake_track(m, {.fps = 60, .first_frame = 5, .last_frame = 4}), InputError);
  EXPECT_THROW(bake_track(m, {.fps = 60, .first_frame = 0, .last_frame = 121}), InputError);
}

// The trail draws the path up to each frame's instant, so a bake flies (and
// keeps the path) as far as its last frame: any range sees the same path up
// to its frames, the same as the whole run's.
TEST(Bake, PathIsTheWholeRunsUpToTheLastFrameWhateverTheRange) {
  const auto m = short_flight();
  const Track whole = bake_track(m, {.fps = 60});
  const Track a = bake_track(m, {.fps = 60, .first_frame = 0, .last_frame = 10});
  const Track b = bake_track(m, {.fps = 60, .first_frame = 100, .last_frame = 110});
  EXPECT_EQ(whole.path_m.size(), 241u);  // 2 s at 1/120 s, both ends
  EXPECT_EQ(a.path_m.size(), 21u);       // to frame 10: 1/6 s
  EXPECT_EQ(b.path_m.size(), 221u);      // to frame 110
  for (std::size_t i = 0; i < b.path_m.size(); ++i) {
    ASSERT_EQ(b.path_m[i], whole.path_m[i]) << i;
    if (i < a.path_m.size()) {
      ASSERT_EQ(a.path_m[i], whole.path_m[i]) << i;
    }
  }
}

// Flown only as far as the last frame asked needs, and the poses are the
// whole run's to the bit.
TEST(Bake, AnEarlyRangeFliesOnlyToItsLastFrame) {
  const auto m = short_flight();
  std::int64_t steps_seen = 0;
  const Track early = bake_track(m, {.fps = 60, .first_frame = 0, .last_frame = 10}, {},
                                 [&](double, const physics::State&) { ++steps_seen; });
  // Frame 10 is at 1/6 s: step 2000 of 24000 at 1/12000 s, the start included.
  EXPECT_EQ(steps_seen, 2001);
  const Track whole = bake_track(m, {.fps = 60});
  for (std::size_t i = 0; i < early.poses.size(); ++i) {
    EXPECT_EQ(early.poses[i].state.z_m, whole.poses[i].state.z_m) << i;
    EXPECT_EQ(early.poses[i].state.vy_m_s, whole.poses[i].state.vy_m_s) << i;
    EXPECT_EQ(early.poses[i].beat_mean_position_m, whole.poses[i].beat_mean_position_m) << i;
  }
}

// The probe's case: one frame of an hour's flight took 2.1 GB, two vectors
// of 24 bytes for every RK4 step. A bake keeps what its poses need: baking
// frame 0 of 600 s (7.2 million steps, 345 MB at 48 bytes a step) stays far
// below that. Measured in a child process, whose peak is its own.
TEST(Bake, MemoryFollowsThePosesNotTheLengthOfTheRun) {
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const Track t = bake_track(short_flight(600.0), {.fps = 60, .first_frame = 0, .last_frame = 2});
    ::_exit(t.poses.size() == 3 ? 0 : 1);
  }
  int status = 0;
  struct rusage usage {};
  ASSERT_EQ(::wait4(pid, &status, 0, &usage), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  const double peak_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB
  EXPECT_LT(peak_mb, 200.0) << "a 600 s bake of 3 frames peaked at " << peak_mb << " MB";
}

}  // namespace
}  // namespace papilio::anim
