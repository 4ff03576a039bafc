// One tile per technique sample for the demo's contact sheet, each built in code (the demo reads no file).
#pragma once

#include <vector>

#include "technique_sample.hpp"

namespace texgraph::demo {

std::vector<program::Tile> techniqueTiles();

} // namespace texgraph::demo
