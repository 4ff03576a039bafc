// texgraph-bump: the lecture's bump mapping (after Blinn) on a plane, a sphere and a torus, from one
// description per variant: --variant precomputed (a map of the height's slopes Bu, Bv made on the CPU),
// forward or central (slopes from the height map in the shader, one texel apart) or normalmap (a
// tangent-space normal map derived from the height), with --height-format rg8|rg16f|rg32f for what the
// variant samples. The height is SINE_BUMPS; the geometry terms n x Ov and n x Ou come from each mesh's
// analytic derivatives. Top row: lit bricks (LIGHTING_PER_PIXEL), bumped; bottom row: the shading normals
// (SURFACE_NORMAL) of the same. texgraph-bench-bump measures each variant's angular error.
#include "bump_material.hpp"
#include "technique_sample.hpp"
#include "texgraph/technique_names.hpp"

#include <iostream>
#include <map>

using namespace texgraph;

int main(int argc, char** argv) {
    CLI::App app("Bump mapping variants on a plane, a sphere and a torus", "texgraph-bump");
    program::TechniqueSampleOptions options;
    options.size = "768x512";
    program::addTechniqueSampleOptions(app, options, "out/bump.png");
    std::string variant = "precomputed", format = "rg16f";
    float scale = 0.03f;
    const std::map<std::string, BumpVariant> variants{{"precomputed", BumpVariant::Precomputed},
                                                      {"forward", BumpVariant::ForwardDifference},
                                                      {"central", BumpVariant::CentralDifference},
                                                      {"normalmap", BumpVariant::NormalMap}};
    const std::map<std::string, BumpStorage> formats{
        {"rg8", BumpStorage::Rg8}, {"rg16f", BumpStorage::Rg16F}, {"rg32f", BumpStorage::Rg32F}};
    app.add_option("--variant", variant, "precomputed, forward, central or normalmap")
        ->capture_default_str()
        ->check(CLI::IsMember({"precomputed", "forward", "central", "normalmap"}));
    app.add_option("--height-format", format, "What the variant samples: rg8, rg16f or rg32f")
        ->capture_default_str()
        ->check(CLI::IsMember({"rg8", "rg16f", "rg32f"}));
    app.add_option("--scale", scale, "Height in world units (the sphere's radius is 1)")
        ->capture_default_str()
        ->check(CLI::Range(0.0f, 1.0f));

    return program::run(app, argc, argv, [&] {
        // 2.5: the torus's tube is about this long per unit of v, so its normal map is made for it.
        const Technique lit =
            samples::bumpedBricks(variants.at(variant), formats.at(format), scale, 12, 2.5f);
        const Technique normals = samples::normalsOf(lit);

        const MeshData shapes[] = {makePlane(1.2f, glm::vec2(0.0f), glm::vec2(1.0f)),
                                   makeUvSphere(1.3f, 96, 48), makeTorus(1.2f, 0.5f, 96, 48)};
        const char* names[] = {"plane", "sphere", "torus"};
        std::vector<program::Tile> sheet;
        for (const Technique* technique : {&lit, &normals})
            for (int i = 0; i < 3; ++i)
                sheet.push_back({.label = std::string(names[i]) + " " + technique->name,
                                 .technique = *technique,
                                 .mesh = shapes[i]});
        const auto result = program::renderSheet(options, sheet, 3);
        for (const auto& marked : result.marked)
            std::cout << "not drawn: " << marked << "\n";
        std::cout << result.plans.front() << "texgraph-bump: wrote " << options.out << " (" << variant << ", "
                  << bumpStorageName(lit.bump.storage) << ", scale " << scale << ")\n";
    });
}
