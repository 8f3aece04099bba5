// lint's checks of animation channels: what a renderer will play from the keys, which
// glTF-Validator does not judge (it checks their format).
#pragma once

#include "gltf/document.hpp"
#include "gltf/node_table.hpp"
#include "ops/lint_collector.hpp"

namespace shrt {

// animation-rotation-hemisphere, animation-rotation-step, animation-gimbal,
// animation-scale-sign, and invalid-animation for a channel or its keys that cannot be
// read. A finding per channel and check, in channel order.
void lint_animations(const Document& doc, const NodeTable& nodes, const LintPolicy& policy, LintCollector& out);

}  // namespace shrt
