#include "technique_sample.hpp"

#include "caption.hpp"
#include "texgraph/coordinate_rebase.hpp"
#include "texgraph/gpu/auto_form.hpp"
#include "texgraph/gpu/render_target.hpp"
#include "texgraph/gpu/technique_renderer.hpp"
#include "texgraph/image_io.hpp"

#include <iostream>

namespace texgraph::program {
namespace {

void paste(Image& sheet, const Image& tile, int x0, int y0) {
    for (int y = 0; y < tile.height; ++y)
        for (int x = 0; x < tile.width; ++x)
            for (int c = 0; c < 4; ++c)
                sheet.at(x0 + x, y0 + y, c) = tile.at(x, y, c);
}

void stripes(Image& sheet, int x0, int y0, int w, int h) {
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const bool red = ((x + y) / 8) % 2 == 0;
            sheet.at(x0 + x, y0 + y, 0) = red ? 0.8f : 0.0f;
            sheet.at(x0 + x, y0 + y, 1) = sheet.at(x0 + x, y0 + y, 2) = 0.0f;
            sheet.at(x0 + x, y0 + y, 3) = 1.0f;
        }
}

} // namespace

void addTechniqueSampleOptions(CLI::App& app, TechniqueSampleOptions& options, const std::string& defaultOut,
                               const std::vector<std::string>& extraForms) {
    options.out = defaultOut;
    app.add_option("--out", options.out, "Output image (.png or .exr)")->capture_default_str();
    app.add_option("--size", options.size, "Image size WxH")->capture_default_str()->check(sizeCheck());
    std::vector<std::string> forms{"multitexture", "multipass", "auto"};
    forms.insert(forms.end(), extraForms.begin(), extraForms.end());
    std::string formHelp;
    for (const auto& form : forms)
        formHelp += (formHelp.empty() ? "" : ", ") + form;
    app.add_option("--form", options.form, formHelp)->capture_default_str()->check(CLI::IsMember(forms));
    app.add_option("--intermediate", options.intermediate,
                   "Multi-pass accumulation: rgba8, rgba16f or rgba32f")
        ->capture_default_str()
        ->check(CLI::IsMember({"rgba8", "rgba16f", "rgba32f"}));
    app.add_flag("!--no-rebase", options.rebase,
                 "Draw texture coordinates as given, without moving them next to the origin first");
    addEngineFlags(app, options.engine);
}

void addLightAndTargetOptions(CLI::App& app, TechniqueSampleOptions& options) {
    app.add_option_function<std::vector<float>>(
           "--light",
           [&options](const std::vector<float>& towards) {
               options.light.towardsLight = {towards[0], towards[1], towards[2]};
           },
           "Direction towards the frame's light X,Y,Z (a technique with a \"light\" of its own keeps it)")
        ->delimiter(',')
        ->expected(3);
    app.add_option_function<float>(
           "--ambient", [&options](float ambient) { options.light.ambient = glm::vec3(ambient); },
           "The frame's ambient light, grey (default 0.15)")
        ->check(CLI::Range(0.0f, 1.0f));
    app.add_option("--target", options.target,
                   "srgb (RGBA8 sRGB, decoded for display) or unorm (RGBA8 UNORM, the values as an OpenGL "
                   "framebuffer holds them)")
        ->transform(CLI::CheckedTransformer(std::map<std::string, TargetFormat>{
            {"srgb", TargetFormat::Rgba8Srgb}, {"unorm", TargetFormat::Rgba8Unorm}}));
}

Image renderTiles(Engine& engine, const std::vector<Tile>& tiles, int columns, std::uint32_t width,
                  std::uint32_t height, Form form, IntermediatePrecision intermediate,
                  const std::filesystem::path& baseDir, SheetResult& result, bool rebase,
                  const DirectionalLight& light, TargetFormat targetFormat) {
    const int rows = (static_cast<int>(tiles.size()) + columns - 1) / columns;
    const auto tileWidth = static_cast<std::uint32_t>(width / static_cast<std::uint32_t>(columns));
    const auto tileHeight = static_cast<std::uint32_t>(height / static_cast<std::uint32_t>(rows));
    const auto& context = engine.context();
    TechniqueRenderer renderer = engine.techniqueRenderer();
    const RenderTarget target(context, {.width = tileWidth, .height = tileHeight, .format = targetFormat});
    Image sheet(static_cast<int>(width), static_cast<int>(height), 4, ColorSpace::Srgb, Precision::U8);
    for (std::size_t i = 0; i < tiles.size(); ++i) {
        const auto& original = tiles[i];
        const MeshData tileMesh =
            original.mesh ? *original.mesh : makePlane(1.0f, original.uvMin, original.uvMax);
        // Far from the origin a float keeps few bits of a coordinate's fraction: move the coordinates next
        // to it in double first, by shifts the samplers' wrap modes do not see.
        const RebasedDraw rebased = rebase ? rebaseCoordinates(original.technique, tileMesh)
                                           : RebasedDraw{original.technique, tileMesh, {}};
        Tile tile = original;
        tile.technique = rebased.technique;
        const int x0 = static_cast<int>(i % static_cast<std::size_t>(columns)) * static_cast<int>(tileWidth);
        const int y0 = static_cast<int>(i / static_cast<std::size_t>(columns)) * static_cast<int>(tileHeight);
        const GpuMesh mesh(context, rebased.mesh);
        const TechniqueDraw draw{.mesh = &mesh};
        TechniqueFrame frame{.camera = Camera::orthographicOverSquare(),
                             .light = light,
                             .clearColor = {0.12f, 0.12f, 0.14f, 1.0f}};
        if (tile.mesh)
            frame.camera =
                tile.camera.value_or(Camera{.eye = {0.0f, -4.0f, 2.0f}, .target = {0.0f, 0.0f, 0.0f}});
        Form tileForm = form;
        try {
            if (form == Form::Auto) {
                const auto choice = chooseFormByMeasurement(
                    context, renderer, tile.technique, std::span(&draw, 1), frame, target,
                    {.intermediate = intermediate,
                     .cacheFile = engine.shaders().cacheDirectory().empty()
                                      ? std::filesystem::path()
                                      : engine.shaders().cacheDirectory() / "auto-forms.json",
                     .baseDir = baseDir});
                tileForm = choice.form;
                std::cout << tile.label << ": AUTO chose " << formName(choice.form) << ": " << choice.why
                          << "\n";
            }
            const Plan plan = compile(tile.technique, {.form = tileForm, .intermediate = intermediate},
                                      context.capabilities());
            renderer.render(plan, tile.technique, std::span(&draw, 1), frame, target, nullptr, baseDir);
            paste(sheet, readback(context, target), x0, y0);
            result.plans.push_back(plan.text());
        } catch (const Error& e) {
            // Only an undefined combination is drawn as marked; anything else is a real error.
            const std::string message = e.what();
            if (message.find("undefined") == std::string::npos) throw;
            stripes(sheet, x0, y0, static_cast<int>(tileWidth), static_cast<int>(tileHeight));
            result.marked.push_back(tile.label + ": " + message);
        }
        drawCaption(sheet, x0, y0, static_cast<int>(tileWidth), static_cast<int>(tileHeight), tile.label);
    }
    return sheet;
}

SheetResult renderSheet(const TechniqueSampleOptions& options, const std::vector<Tile>& tiles, int columns,
                        const std::filesystem::path& baseDir) {
    const auto [width, height] = parseSize(options.size);
    auto engine = createEngine(options.engine);
    SheetResult result;
    const Image sheet = renderTiles(*engine, tiles, columns, width, height, *formFromName(options.form),
                                    *intermediateFromName(options.intermediate), baseDir, result,
                                    options.rebase, options.light, options.target);
    writeImage(options.out, sheet);
    for (const auto& marked : result.marked)
        std::cout << "marked, not drawn: " << marked << "\n";
    return result;
}

} // namespace texgraph::program
