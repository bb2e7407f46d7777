// What a flight cache was made for, and how a run that differs is told.
#include "clip/cast_cache.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "base/input_error.h"

namespace papilio::clip {
namespace {

std::string refusal(const std::vector<std::string>& cached, const std::vector<std::string>& now) {
  try {
    check_cache_identity(cached, now, "shot.papilio-cache");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const std::vector<std::string> kMade = {"scene 00000000000000aa", "set flock.count=12",
                                        "model 00000000000000bb", "render.fps 60",
                                        "allow_misses no"};

TEST(CastCache, TheSameRunIsAcceptedAndEachDifferenceNamed) {
  EXPECT_EQ(refusal(kMade, kMade), "");
  auto with = [](std::size_t i, const std::string& line) {
    std::vector<std::string> v = kMade;
    v[i] = line;
    return v;
  };
  EXPECT_NE(refusal(kMade, with(1, "set flock.count=13")).find("flock.count was 12, now 13"),
            std::string::npos);
  EXPECT_NE(refusal(kMade, with(3, "render.fps 30")).find("render.fps was 60, now 30"),
            std::string::npos);
  EXPECT_NE(refusal(kMade, with(0, "scene 00000000000000cc"))
                .find("the scene file is not the one it was made from (digest "
                      "00000000000000aa then, 00000000000000cc now)"),
            std::string::npos);
  std::vector<std::string> added = kMade;
  // A named string: GCC 12 misreads an inserted temporary's bounds (-Warray-bounds).
  const std::string mass = "set butterfly.mass_kg=3e-4";
  added.insert(added.begin() + 2, mass);
  EXPECT_NE(refusal(kMade, added).find("this run adds 'set butterfly.mass_kg=3e-4'"),
            std::string::npos);
  std::vector<std::string> lacking = kMade;
  lacking.erase(lacking.begin() + 1);
  EXPECT_NE(
      refusal(kMade, lacking).find("it was made with 'set flock.count=12', which this run lacks"),
      std::string::npos);
  const std::string what = refusal(kMade, with(2, "model 00000000000000dd"));
  EXPECT_NE(what.find("shot.papilio-cache: this flight cache was made for another run: model was"),
            std::string::npos)
      << what;
  EXPECT_NE(what.find("papilio simulate --cache"), std::string::npos) << what;
}

TEST(CastCache, OnlyKeysOfTheLookAreLeftOut) {
  for (const char* key : {"render.width_px", "render.msaa", "render.output", "camera.mode",
                          "camera.file", "environment.style", "environment.sun_direction"})
    EXPECT_TRUE(look_only_key(key)) << key;
  for (const char* key : {"render.fps", "render.time_scale", "render.motion_blur_samples",
                          "flock.count", "butterfly.mass_kg", "environment.ground_height_m",
                          "path.clearance_m", "set.file", "model.file", "stroke.frequency_hz"})
    EXPECT_FALSE(look_only_key(key)) << key;
}

}  // namespace
}  // namespace papilio::clip
