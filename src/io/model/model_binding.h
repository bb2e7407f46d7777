#pragma once
// Resolves the [model] section's node names (body, wings) to node indices.

#include <string>

#include "scene/model.h"

namespace papilio::io {

// Throws InputError "model FILE has no node 'X' (for [model] key Y); its nodes
// are: a, b, c" when a name is missing. Names match exactly (case-sensitive).
scene::ModelBinding bind_model_nodes(const scene::Model& model, const std::string& body,
                                     const std::string& left_wing, const std::string& right_wing,
                                     const std::string& file_for_messages);

}  // namespace papilio::io
