// EYE_LINEAR planes are fixed when they are given: a plane p set under modelview M acts as p * M^-1 (a row
// vector times the inverse), so it measures the vertex in the space the plane was written in. One rule for
// the shaders' planes and the reference's, in double (the reference page warns that a poorly conditioned M
// loses accuracy).
#pragma once
#include "texgraph/error.hpp"

#include <glm/glm.hpp>

namespace texgraph {

// M^-1; a singular M is an error (its planes are undefined), not a matrix of infinities.
inline glm::dmat4 eyePlaneTransform(const glm::mat4& modelView) {
    const glm::dmat4 m(modelView);
    if (glm::determinant(m) == 0.0)
        throw Error(
            "EYE_LINEAR texgen: the eye-plane modelview matrix is singular, so the planes are undefined");
    return glm::inverse(m);
}

} // namespace texgraph
