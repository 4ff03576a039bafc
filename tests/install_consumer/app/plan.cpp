// The installed core alone (texgraph::core, no Vulkan headers): lowers the lecture's light-mapped surface for
// a device described by hand and prints both plans.
#include <iostream>
#include <texgraph/texgraph.hpp>

int main() {
    const texgraph::Technique technique = texgraph::parseTechnique(R"({
        "name": "light-mapped wall",
        "stages": [
            {"texture": {"procedural": {"kind": "BRICKS", "cells": 8}}, "texCoord": {"source": "UV0"},
             "mode": "REPLACE"},
            {"texture": {"procedural": {"kind": "NOISE", "cells": 2, "seed": 13}, "baseFormat": "LUMINANCE"},
             "texCoord": {"source": "UV1"}, "mode": "MODULATE"}
        ]
    })",
                                                                   "plan.cpp");
    texgraph::DeviceCapabilities device;
    device.maxPerStageSamplers = 16;
    device.maxImageDimension2D = 4096;
    for (const texgraph::Form form : {texgraph::Form::MultiTexture, texgraph::Form::MultiPass})
        std::cout << texgraph::compile(technique, {.form = form}, device).text() << "\n";
}
