// texgraph-texture: shows any image file on a quad with a chosen wrap mode and filter, the lecture's
// "what happens outside the 0-1 range?" made visible: --uv-min -1 --uv-max 2 tiles it three times across.
#include "program.hpp"
#include "texgraph/gpu/render_target.hpp"
#include "texgraph/gpu/textured_renderer.hpp"
#include "texgraph/image_io.hpp"
#include "texgraph/mesh.hpp"

#include <iostream>

int main(int argc, char** argv) {
    CLI::App app("Show an image on a quad with a wrap mode and a filter", "texgraph-texture");
    std::string input, out = "texture.png", wrap = "REPEAT", filter = "LINEAR", colorSpace = "srgb";
    float uvMin = -1.0f, uvMax = 2.0f;
    std::uint32_t size = 512;
    texgraph::program::EngineFlags engineFlags;
    app.add_option("image", input, "Image file (PNG, JPEG, HDR, EXR, TIFF, ...)")->required();
    app.add_option("--out", out, "Output image (.png or .exr)")->capture_default_str();
    app.add_option("--wrap", wrap, "REPEAT, MIRRORED_REPEAT, CLAMP_TO_EDGE or CLAMP_TO_BORDER")
        ->capture_default_str();
    app.add_option("--filter", filter, "NEAREST or LINEAR")->capture_default_str();
    app.add_option("--color-space", colorSpace, "srgb (colour) or linear (data)")
        ->capture_default_str()
        ->check(CLI::IsMember({"srgb", "linear"}));
    app.add_option("--uv-min", uvMin, "Texture coordinate at the top-left corner")->capture_default_str();
    app.add_option("--uv-max", uvMax, "Texture coordinate at the bottom-right corner")->capture_default_str();
    app.add_option("--size", size, "Output size in pixels (square)")
        ->capture_default_str()
        ->check(CLI::Range(1u, 8192u));
    texgraph::program::addEngineFlags(app, engineFlags);

    return texgraph::program::run(app, argc, argv, [&] {
        const auto wrapMode = texgraph::wrapFromName(wrap);
        const auto filterMode = texgraph::filterFromName(filter);
        if (!wrapMode) throw texgraph::Error("unknown wrap mode \"" + wrap + "\"");
        if (!filterMode) throw texgraph::Error("unknown filter \"" + filter + "\"");
        // Read the input before touching the device: a bad file fails fast and writes nothing.
        const auto image = texgraph::readImage(input, colorSpace == "srgb" ? texgraph::ColorSpace::Srgb
                                                                           : texgraph::ColorSpace::Linear);
        auto engine = texgraph::program::createEngine(engineFlags);
        const auto& context = engine->context();
        const auto texture = texgraph::Texture::create2D(context, image, {.name = input});
        texgraph::SamplerDesc sampler = texgraph::SamplerDesc::trilinear(*wrapMode);
        sampler.magFilter = sampler.minFilter = *filterMode;
        sampler.borderColor = {1.0f, 0.0f, 1.0f, 1.0f};
        const texgraph::GpuMesh quad(context, texgraph::makePlane(1.0f, {uvMin, uvMin}, {uvMax, uvMax}));
        texgraph::TexturedRenderer renderer = engine->texturedRenderer();
        const texgraph::RenderTarget target(context, {.width = size, .height = size, .depth = false});
        const texgraph::TexturedDraw draw{
            .mesh = &quad, .texture = &texture, .sampler = sampler, .lit = false};
        const texgraph::TexturedScene scene{.camera = texgraph::Camera::orthographicOverSquare()};
        renderer.render(target, scene, std::span(&draw, 1));
        texgraph::writeImage(out, texgraph::readback(context, target));
        std::cout << "texgraph-texture: wrote " << out << "\n";
    });
}
