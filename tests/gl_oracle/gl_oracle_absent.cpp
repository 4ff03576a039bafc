// The oracle in a build without OSMesa: it draws nothing, and the tests skip with kGlOracleMissing.
#include "gl_oracle.hpp"
#include "texgraph/error.hpp"

namespace texgraph::testing {

bool glOracleAvailable() {
    return false;
}

GlRender renderWithGl(const Technique&, const GlScene&) {
    throw Error(kGlOracleMissing);
}

GlTimedRender timeWithGl(const Technique&, const GlScene&, int, int, GlForm) {
    throw Error(kGlOracleMissing);
}

} // namespace texgraph::testing
