#pragma once
// Paints the Papilio xuthus upperside into an RGBA texture laid over the wing
// rectangle of wing_pattern.h (u = x, v from kWingZTop down to kWingZBottom).
// Alpha is 0 outside the outline (the material alpha-cuts at 0.5).

#include "scene/model.h"

namespace papilio::tools {

Image paint_wing_texture(int width_px, int height_px);

}  // namespace papilio::tools
