// glAlphaFunc (and the comparison glDepthFunc shares with it) in double precision.
#include "reference/reference_technique.hpp"

#include <algorithm>
#include <cmath>

namespace texgraph {

bool referenceCompare(CompareFunction function, double value, double reference) {
    switch (function) {
    case CompareFunction::Never:
        return false;
    case CompareFunction::Less:
        return value < reference;
    case CompareFunction::Equal:
        return value == reference;
    case CompareFunction::LessOrEqual:
        return value <= reference;
    case CompareFunction::Greater:
        return value > reference;
    case CompareFunction::NotEqual:
        return value != reference;
    case CompareFunction::GreaterOrEqual:
        return value >= reference;
    case CompareFunction::Always:
        return true;
    }
    return true;
}

bool referenceAlphaTest(const AlphaTest& alphaTest, double unquantizedAlpha) {
    if (alphaTest.exact)
        return referenceCompare(alphaTest.function, std::clamp(unquantizedAlpha, 0.0, 1.0),
                                std::clamp(static_cast<double>(alphaTest.reference), 0.0, 1.0));
    // GL compares at the fixed-point precision of the framebuffer's alpha: both values in 8-bit steps, so
    // that EQUAL means "the same stored alpha" and a stage stored in a half-float intermediate tests the
    // same.
    const double reference =
        std::round(std::clamp(static_cast<double>(alphaTest.reference), 0.0, 1.0) * 255.0);
    const double alpha = std::round(std::clamp(unquantizedAlpha, 0.0, 1.0) * 255.0);
    return referenceCompare(alphaTest.function, alpha, reference);
}

} // namespace texgraph
