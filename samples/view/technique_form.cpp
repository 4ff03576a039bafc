#include "technique_form.hpp"

#include "texgraph/error.hpp"
#include "texgraph/technique_json.hpp"

#include <sstream>

namespace texview {

texgraph::SceneForm sceneFormOf(const Options& o) {
    // The option's checks admit only the names these parse.
    return texgraph::SceneForm{.form = *texgraph::formFromName(o.form),
                               .intermediate = *texgraph::intermediateFromName(o.intermediate)};
}

texgraph::ViewSettings settingsOf(const Options& o) {
    const texgraph::ToneMapper toneMapper =
        texgraph::toneMapperFromName(o.toneMapper).value_or(texgraph::ToneMapper::Neutral);
    texgraph::ViewSettings settings{
        .look = texgraph::toneMappedLook(
            {.shading = o.shading == "pbr" ? texgraph::ViewShading::Pbr : texgraph::ViewShading::Classic,
             .debug = texgraph::viewDebugFromName(o.debugView).value_or(texgraph::ViewDebug::None)},
            toneMapper, sceneFormOf(o).intermediate),
        .exposure = o.exposure,
        .toneMapper = toneMapper,
        .environmentYawDegrees = o.envRotation,
        .environmentIntensity = o.envIntensity};
    if (const auto color = parseBackgroundColor(o.background))
        settings.clearColor = {(*color)[0], (*color)[1], (*color)[2], 1.0f};
    return settings;
}

namespace {

int materialNamed(const texgraph::ViewScene& scene, const std::string& name, const std::string& option) {
    for (std::size_t m = 0; m < scene.materials.size(); ++m)
        if (scene.materials[m].name == name) return static_cast<int>(m);
    if (!name.empty() && name.find_first_not_of("0123456789") == std::string::npos && name.size() < 9 &&
        std::stoul(name) < scene.materials.size())
        return static_cast<int>(std::stoul(name));
    std::string known;
    for (std::size_t m = 0; m < scene.materials.size(); ++m)
        known += (m ? ", " : "") + std::to_string(m) +
                 (scene.materials[m].name.empty() ? "" : " \"" + scene.materials[m].name + "\"");
    throw texgraph::Error("--technique " + option + ": " + scene.path.filename().string() +
                          " has no material named or numbered \"" + name +
                          "\" (materials: " + (known.empty() ? "none" : known) + ")");
}

} // namespace

texgraph::MaterialTechniqueOptions loweringOf(const Options& o, const texgraph::ViewScene& scene,
                                              const texgraph::TextureSource& environment) {
    texgraph::MaterialTechniqueOptions lowering{.lightmaps = o.lightmap != "off",
                                                .prelit = o.lightmap == "prelit",
                                                .punctualLights = o.punctualLights == "on",
                                                .look = settingsOf(o).look,
                                                .reflection = environment};
    // The environment behind the scene where one is given (as the glTF Sample Viewer shows it), else the
    // clear colour.
    const std::string background =
        o.background.empty() ? (o.env == "procedural" ? "color" : "env") : o.background;
    using Background = texgraph::MaterialTechniqueOptions::Background;
    lowering.background = background == "env"    ? Background::Environment
                          : background == "blur" ? Background::Blurred
                                                 : Background::Color;
    for (const std::string& option : o.techniques) {
        const auto equals = option.find('=');
        const bool extend = equals > 0 && option[equals - 1] == '+';
        const std::string name = option.substr(0, extend ? equals - 1 : equals);
        const std::filesystem::path file = option.substr(equals + 1);
        lowering.overrides.push_back({.material = materialNamed(scene, name, option),
                                      .technique = texgraph::readTechniqueFile(file),
                                      .baseDir = file.parent_path(),
                                      .replace = !extend,
                                      .file = file.filename().string()});
    }
    return lowering;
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
