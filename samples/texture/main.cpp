// texgraph-texture: shows any image file on a quad with a chosen wrap mode and filter, the lecture's
// "what happens outside the 0-1 range?" made visible: --uv-min -1 --uv-max 2 tiles it three times across.
#include "program.hpp"
#include "texgraph/gpu/render_target.hpp"
#include "texgraph/gpu/textured_renderer.hpp"
#include "texgraph/image_io.hpp"
#include "texgraph/mesh.hpp"

#include <algorithm>
#include <cctype>
#include <iostream>

int main(int argc, char** argv) {
    CLI::App app("Show an image on a quad with a wrap mode and a filter", "texgraph-texture");
    std::string input, out = "texture.png", wrap = "repeat", filter = "linear", colorSpace = "srgb";
    float uvMin = -1.0f, uvMax = 2.0f;
    std::string size = "512x512";
    texgraph::program::EngineFlags engineFlags;
    app.add_option("image", input, "Image file (PNG, JPEG, HDR, EXR, TIFF, ...)")->required();
    app.add_option("--out", out, "Output image (.png or .exr)")->capture_default_str();
    app.add_option("--wrap", wrap, "repeat, mirrored_repeat, clamp_to_edge or clamp_to_border")
        ->capture_default_str()
        ->check(CLI::IsMember({"repeat", "mirrored_repeat", "clamp_to_edge", "clamp_to_border"}, CLI::ignore_case));
    app.add_option("--filter", filter, "nearest or linear")
        ->capture_default_str()
        ->check(CLI::IsMember({"nearest", "linear"}, CLI::ignore_case));
    app.add_option("--color-space", colorSpace, "srgb (colour) or linear (data)")
        ->capture_default_str()
        ->check(CLI::IsMember({"srgb", "linear"}));
    app.add_option("--uv-min", uvMin, "Texture coordinate at the top-left corner")->capture_default_str();
    app.add_option("--uv-max", uvMax, "Texture coordinate at the bottom-right corner")->capture_default_str();
    app.add_option("--size", size, "Output size WxH, square, each side at most 8192")
        ->capture_default_str()
        ->check(texgraph::program::sizeCheck());
    texgraph::program::addEngineFlags(app, engineFlags);

    return texgraph::program::run(app, argc, argv, [&] {
        // The engine's names are the GL ones (REPEAT, NEAREST); the command line's are their lower case.
        auto upper = [](std::string text) {
            std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::toupper(c); });
            return text;
        };
        const auto wrapMode = texgraph::wrapFromName(upper(wrap));
        const auto filterMode = texgraph::filterFromName(upper(filter));
        if (!wrapMode || !filterMode) throw CLI::ValidationError("--wrap/--filter", "unknown value");
        const auto [side, height] = texgraph::program::parseSize(size);
        if (side != height || side > 8192)
            throw CLI::ValidationError("--size", "must be square with sides at most 8192, got " + size);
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
        const texgraph::RenderTarget target(context, {.width = side, .height = side, .depth = false});
        const texgraph::TexturedDraw draw{
            .mesh = &quad, .texture = &texture, .sampler = sampler, .lit = false};
        const texgraph::TexturedScene scene{.camera = texgraph::Camera::orthographicOverSquare()};
        renderer.render(target, scene, std::span(&draw, 1));
        texgraph::writeImage(out, texgraph::readback(context, target));
        std::cout << "texgraph-texture: wrote " << out << "\n";
    });
}
