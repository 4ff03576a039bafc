// Rewrites glslang's info log, whose lines look like
//   ERROR: inc/lighting.glsl:12: 'colr' : undeclared identifier
// into texgraph's error message: each error with the offending source line under it, then the variant:
//   inc/lighting.glsl:12: error: 'colr' : undeclared identifier
//       12 |     outColor = colr;
//   variant: NAME=1 OTHER=0
#pragma once

#include "shaders/includer.hpp"

#include <string>
#include <string_view>

namespace texgraph::shader {

// `sources` holds the text of every file glslang saw, by the name it was given; errors without a location
// (link errors, for example) are attributed to `fileName`.
std::string formatGlslangErrors(std::string_view infoLog, const SourceTexts& sources,
                                std::string_view fileName, std::string_view variant);

} // namespace texgraph::shader
