#include "anim/track.h"

namespace papilio::anim {

double frame_time_s(double fps, double time_scale, std::int64_t frame) {
  return static_cast<double>(frame) / (fps * time_scale);
}

}  // namespace papilio::anim
