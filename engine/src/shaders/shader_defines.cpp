#include "shaders/shader_defines.hpp"

#include "texgraph/error.hpp"

#include <algorithm>

namespace texgraph::shader {

namespace {

bool isIdentifierStart(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool isIdentifierChar(char c) {
    return isIdentifierStart(c) || (c >= '0' && c <= '9');
}

bool isIdentifier(const std::string& name) {
    return !name.empty() && isIdentifierStart(name.front()) &&
           std::all_of(name.begin(), name.end(), isIdentifierChar);
}

} // namespace

void checkDefines(const std::vector<ShaderDefine>& defines) {
    for (const ShaderDefine& define : defines) {
        if (!isIdentifier(define.name))
            throw Error("shader define name '" + define.name + "' is not a GLSL identifier");
        if (define.value.find_first_of("\r\n") != std::string::npos)
            throw Error("shader define " + define.name + " has a line break in its value");
    }
}

std::string preambleFor(const std::vector<ShaderDefine>& defines) {
    std::string preamble = "#extension GL_GOOGLE_include_directive : require\n";
    for (const ShaderDefine& define : defines)
        preamble += "#define " + define.name + " " + define.value + "\n";
    return preamble;
}

std::string describeVariant(const std::vector<ShaderDefine>& defines) {
    if (defines.empty()) return "(no defines)";
    std::string description;
    for (const ShaderDefine& define : defines) {
        if (!description.empty()) description += ' ';
        description += define.name + "=" + define.value;
    }
    return description;
}

} // namespace texgraph::shader
