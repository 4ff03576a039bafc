// How a glTF scene is looked at: the camera (orbiting the scene's bounds, or one of the file's), what is
// shown (the shaded colour, classic shading, or a debug view of one material input) and the frame's light.
// No Vulkan types: the scene's renderer (gpu/scene_technique_renderer.hpp) lowers each to techniques.
#pragma once

#include "texgraph/plan.hpp"
#include "texgraph/technique.hpp"
#include "texgraph/tone_map.hpp"
#include "texgraph/view_analysis.hpp"
#include "texgraph/view_scene.hpp"

#include <array>
#include <glm/glm.hpp>
#include <optional>
#include <string_view>

namespace texgraph {

// What a debug view shows instead of the shaded colour (material_technique.hpp lowers each).
enum class ViewDebug {
    None,
    BaseColor,
    Normal,
    Metallic,
    Roughness,
    Occlusion,
    Emissive,
    TexCoord0,
    TexCoord1,
    Lightmap, // the MOZ_lightmap light on a white surface
};
inline constexpr ViewDebug kViewDebugViews[] = {
    ViewDebug::None,      ViewDebug::BaseColor, ViewDebug::Normal,   ViewDebug::Metallic,
    ViewDebug::Roughness, ViewDebug::Occlusion, ViewDebug::Emissive, ViewDebug::TexCoord0,
    ViewDebug::TexCoord1, ViewDebug::Lightmap};
std::string_view viewDebugName(ViewDebug view); // "none", "base-color", "normal", ... "uv1", "lightmap"
std::optional<ViewDebug> viewDebugFromName(std::string_view name);

// Where the camera is: view and projection matrices (the engine's clip convention, camera.hpp) and the eye.
struct ViewFrame {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    glm::vec3 eye{0.0f};
};
// Looks at the centre of the scene's bounds from `yawDegrees` about +y (0: from +z, glTF's front) and
// `pitchDegrees` above the horizon; `distance` 0: the nearest at which the whole bounding box is in view
// (45 degrees vertically), plus 5%.
// `pan` moves the point looked at (and the camera with it) from the bounds' centre.
ViewFrame orbitFrame(const ViewScene& scene, float aspect, float yawDegrees = 0.0f, float pitchDegrees = 0.0f,
                     float distance = 0.0f, glm::vec3 pan = glm::vec3(0.0f));
// The file's camera (its aspect ratio where it has one, else `aspect`; an infinite far plane is made finite
// at 1e4 times the near one, beyond any scene it was framed for).
ViewFrame cameraFrame(const ViewCamera& camera, float aspect);

// What a frame shows: the shading and debug view choose the techniques, and the range of their values
// (UNBOUNDED where a tone curve follows: toneMappedLook); the rest are the frame's values.
struct ViewLook {
    ViewShading shading = ViewShading::Pbr;
    ViewDebug debug = ViewDebug::None;
    ValueRange values = ValueRange::Unit;
    auto operator<=>(const ViewLook&) const = default;
};

// `look` with the value range a tone curve needs: UNBOUNDED for a shaded look under a curve other than
// none; a debug view shows its input's values as they are (UNIT), not through the curve. An RGBA8
// intermediate clamps what the multi-pass form combines, as legacy hardware's framebuffer did: its looks
// keep UNIT values (and the curve has nothing above 1 to bend).
ViewLook toneMappedLook(ViewLook look, ToneMapper mapper,
                        IntermediatePrecision intermediate = IntermediatePrecision::Rgba16F);

struct ViewSettings {
    ViewLook look;
    float exposure = 1.0f;
    // What brings the drawn light into the picture where the look's values are UNBOUNDED (an 8-bit picture;
    // a float one keeps them linear). With UNIT values the stages have clamped already: no curve applies.
    ToneMapper toneMapper = ToneMapper::None;
    // The environment turned about glTF's up by this many degrees, and its light scaled (the image
    // lighting, the background and classic shading's reflection; punctual lights and emission keep theirs).
    float environmentYawDegrees = 0.0f;
    float environmentIntensity = 1.0f;
    std::array<float, 4> clearColor{0.1f, 0.1f, 0.1f, 1.0f}; // linear
    // Classic shading's light, in glTF's frame (towards the light).
    glm::vec3 lightDirection{0.3f, 0.8f, 0.5f};
    glm::vec3 lightColor{1.0f};
    glm::vec3 ambient{0.25f};
};

} // namespace texgraph
