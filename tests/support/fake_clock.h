#pragma once
// A clock a progress test moves by hand (clip/progress.h takes any clock).

#include "clip/progress.h"

namespace papilio::testing {

struct FakeClock {
  clip::ProgressReporter::TimePoint now{};
  clip::ProgressReporter::Clock function() {
    return [this] { return now; };
  }
};

}  // namespace papilio::testing
