#include "render/passes/trail_pass.h"

namespace papilio::render::detail {

TrailPass::TrailPass()
    : program_("trail", {{GL_VERTEX_SHADER, {"trail.vert"}},
                         {GL_GEOMETRY_SHADER, {"trail.geom"}},
                         {GL_FRAGMENT_SHADER, {"trail.frag"}}}),
      world_to_clip_(program_.uniform("u_world_to_clip")),
      viewport_(program_.uniform("u_viewport_px")),
      width_(program_.uniform("u_width_px")),
      color_(program_.uniform("u_color")),
      vertex_array_(GlKind::vertex_array),
      points_(GlKind::buffer) {
  glBindVertexArray(vertex_array_.id());
  glBindBuffer(GL_ARRAY_BUFFER, points_.id());
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void TrailPass::draw(const scene::FrameDrawList& frame, const FrameConstants& constants,
                     int viewport_width_px, int viewport_height_px) {
  const std::vector<glm::vec3>& points = frame.trail.points_m;
  if (points.size() < 2) return;
  upload_dynamic(points_, points.data(), points.size() * sizeof(glm::vec3), capacity_bytes_);

  program_.use();
  set_uniform(world_to_clip_, constants.world_to_clip);
  set_uniform(viewport_, glm::vec2(static_cast<float>(viewport_width_px),
                                   static_cast<float>(viewport_height_px)));
  set_uniform(width_, frame.trail.width_px);
  set_uniform(color_, frame.trail.color_linear);
  // Premultiplied-style "over": colour by alpha, alpha by one, so transparent
  // output keeps coverage in alpha (un-premultiplied after readback).
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  // Its depth written, the last thing in the layer: with a set, the
  // composite marks the trail's pixels by it, so that only plants nearer
  // than the trail are drawn over it (plant_pass.h).
  glBindVertexArray(vertex_array_.id());
  glDrawArrays(GL_LINE_STRIP, 0, static_cast<GLsizei>(points.size()));
  glDisable(GL_BLEND);
}

}  // namespace papilio::render::detail
