// The scenes texgraph-bench-gl times against OpenGL: chains of one to four texture stages on a magnified
// quad, and A*B + C*D with C*D a FRAMEBUFFER pass (GL's multi-pass form, which the fused form folds).
#pragma once

#include "texgraph/technique.hpp"

#include <vector>

namespace texbench {

std::vector<texgraph::Technique> glComparisonScenes();

} // namespace texbench
