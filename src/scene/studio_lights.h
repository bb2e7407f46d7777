#pragma once
// environment.style = "studio": three-point light placed from the camera, as
// a photographer's lights stand round the set, so any camera (an orbit, a
// follow) sees a lit front, a softer side and a bright outline.
//  - key: the sun (it alone casts shadows), 45° to the camera's left, 40° up;
//  - fill: from the camera's right, low, at 0.3 of the key;
//  - rim: from behind the subject and above, at 0.7 of the key: it outlines
//    the body and shows the wings' pattern through them.

#include "scene/draw_list.h"

namespace papilio::scene {

inline constexpr float kStudioFillRatio = 0.3f;
inline constexpr float kStudioRimRatio = 0.7f;

// Sets f.sun.direction_to_sun and f.extra_lights from f.camera.view; the
// key's colour and intensity stay the scene's sun's.
void place_studio_lights(FrameDrawList& f);

}  // namespace papilio::scene
