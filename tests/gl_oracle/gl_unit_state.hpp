// One texture unit's fixed-function state from one texgraph stage: its texture (the engine's own image and
// mip levels), sampler parameters, texture environment (env mode or COMBINE), texgen and texture matrix.
// Each function sets state on the active texture unit of the current OpenGL context.
#pragma once

#include "texgraph/technique.hpp"

#include <filesystem>

namespace texgraph::testing::gl {

// Creates a 2D texture from the stage's source with every level the engine makes (glTexImage2D per level,
// the base format as GL's internal format) and binds it to the active unit with the stage's sampler.
// Returns the GL texture name; the caller deletes it.
unsigned int uploadStageTexture(const Stage& stage, const std::filesystem::path& baseDir);

// GL_TEXTURE_ENV_MODE (or GL_COMBINE with its functions, sources, operands and scales) and
// GL_TEXTURE_ENV_COLOR.
void applyTextureEnvironment(const Stage& stage);

// glTexGen for a texgen source (nothing for UV0/UV1). EYE_LINEAR planes are given under the stage's
// eyePlaneModelView, so the modelview is changed: callers load the draw's modelview afterwards.
void applyTexgen(const TexCoordDesc& texCoord);

} // namespace texgraph::testing::gl
