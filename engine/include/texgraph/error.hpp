// texgraph reports environmental failures (a missing file, a GLSL error, no device, bad JSON) by throwing
// texgraph::Error whose message already names the file, line or JSON path; programs print it and exit 1.
#pragma once

#include <stdexcept>
#include <string>

namespace texgraph {

class Error : public std::runtime_error {
public:
    explicit Error(const std::string& message) : std::runtime_error(message) {}
};

} // namespace texgraph
