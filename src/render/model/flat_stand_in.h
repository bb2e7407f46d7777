#pragma once
// Internal (CPU only): a far stand-in for a flat, alpha-cut, textured mesh
// (a wing): two triangles over its outline's box in its own plane, with the
// UVs and normals of the mesh's own affine fit. The texture's alpha then cuts
// the quad to the same outline. llvmpipe's 4x MSAA pays per triangle touched,
// and a wing is ~200 thin slivers: a flock's distant wings drawn as quads
// cost a third as much (docs/flocks.md).
//
// Made only when it is exact: every vertex within 1e-3 of the plane (of the
// outline's size), UVs within 1e-3 and normals within 1e-2 of the fit, and
// no texel the alpha keeps inside the quad but more than 1.5 texels outside
// the mesh's triangles.

#include <optional>

#include "base/image.h"
#include "scene/model.h"

namespace papilio::render::detail {

std::optional<scene::Mesh> flat_stand_in(const scene::Mesh& mesh, const scene::Material& material,
                                         const Image* texture);

}  // namespace papilio::render::detail
