// Fuzz target: technique JSON (parseTechnique), as sample programs and texgraph-bench read it. A
// texgraph::Error is the expected answer to a bad document; anything else is a finding.
#include "texgraph/error.hpp"
#include "texgraph/technique_json.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        (void)texgraph::parseTechnique(std::string_view(reinterpret_cast<const char*>(data), size),
                                       "fuzz input");
    } catch (const texgraph::Error&) {
    }
    return 0;
}
