// glAlphaFunc in double precision.
#include "texgraph/reference_technique.hpp"

#include <algorithm>

namespace texgraph {

bool referenceAlphaTest(const AlphaTest& alphaTest, double alpha) {
    const double reference = std::clamp(static_cast<double>(alphaTest.reference), 0.0, 1.0);
    switch (alphaTest.function) {
    case CompareFunction::Never:
        return false;
    case CompareFunction::Less:
        return alpha < reference;
    case CompareFunction::Equal:
        return alpha == reference;
    case CompareFunction::LessOrEqual:
        return alpha <= reference;
    case CompareFunction::Greater:
        return alpha > reference;
    case CompareFunction::NotEqual:
        return alpha != reference;
    case CompareFunction::GreaterOrEqual:
        return alpha >= reference;
    case CompareFunction::Always:
        return true;
    }
    return true;
}

} // namespace texgraph
