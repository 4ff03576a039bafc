#include "technique_form.hpp"

#include "texgraph/error.hpp"

#include <sstream>

namespace texview {

std::optional<texgraph::SceneForm> sceneFormOf(const Options& o) {
    if (o.form == "shader") return std::nullopt;
    if (o.shading != "pbr" || o.debugView != "none")
        throw texgraph::Error(
            "--form " + o.form +
            " draws the metallic-roughness materials; --shading classic and --debug-view are "
            "the viewer's own shader's (--form shader)");
    // The option's checks admit only the names these parse.
    return texgraph::SceneForm{.form = *texgraph::formFromName(o.form),
                               .intermediate = *texgraph::intermediateFromName(o.intermediate)};
}

std::string explainTechniques(const texgraph::ViewScene& scene,
                              const texgraph::SceneTechniqueRenderer& renderer,
                              const std::vector<texgraph::Plan>& plans) {
    std::ostringstream out;
    const auto& techniques = renderer.techniques();
    out << techniques.size() << (techniques.size() == 1 ? " technique" : " techniques") << " for "
        << scene.primitives.size() << " primitives:\n";
    for (std::size_t t = 0; t < techniques.size(); ++t) {
        out << "technique \"" << techniques[t].technique.name << "\":";
        for (std::size_t p = 0; p < scene.primitives.size(); ++p)
            if (renderer.primitiveTechnique()[p] == static_cast<int>(t))
                out << "\n  draws " << scene.primitives[p].name;
        for (const std::string& note : techniques[t].notes)
            out << "\n  note: " << note;
        out << "\n" << plans[t].text() << "\n";
    }
    return out.str();
}

} // namespace texview
