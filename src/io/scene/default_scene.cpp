#include "io/scene/scene_file.h"

namespace papilio::io {

// MODEL.md "Parameters and defaults": the paper's swallowtail (Papilio xuthus).
std::string_view default_scene_toml() {
  return R"toml(# papilio default scene: the paper's swallowtail (MODEL.md table)
[air]
density_kg_m3 = 1.28
drag_coefficient = 2.2
gravity_m_s2 = 9.8

[butterfly]
mass_kg = 0.319e-3
wing_length_m = 0.055
wing_width_m = 0.05
wing_shape = "widening"
body_area_m2 = 1.0e-4

[stroke]
frequency_hz = 10.0
amplitude_deg = 90.0
phi_up_deg = 12.77
phi_down_deg = 0.0

[simulation]
duration_s = 20.0
time_step_s = 8.3333333333333331e-05  # 1/12000 s
)toml";
}

}  // namespace papilio::io
