// Image file round trips, reading every supported input format, error reporting and atomic writes; also the
// precision quantization and sRGB transfer functions the files depend on.
#include "texgraph/error.hpp"
#include "texgraph/image.hpp"
#include "texgraph/image_io.hpp"

#include <OpenImageIO/imageio.h>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <gtest/gtest.h>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using texgraph::ColorSpace;
using texgraph::Error;
using texgraph::Image;
using texgraph::Precision;

namespace {

// A fresh, uniquely named directory for one test, removed afterwards.
class ScratchDirectory {
public:
    ScratchDirectory() {
        std::random_device entropy;
        path_ = fs::temp_directory_path() /
                ("texgraph-image-io-" + std::to_string(entropy()) + "-" + std::to_string(entropy()));
        fs::create_directories(path_);
    }
    ~ScratchDirectory() {
        std::error_code ignored;
        fs::remove_all(path_, ignored);
    }
    ScratchDirectory(const ScratchDirectory&) = delete;
    ScratchDirectory& operator=(const ScratchDirectory&) = delete;

    const fs::path& path() const { return path_; }
    fs::path operator/(const std::string& name) const { return path_ / name; }

    std::vector<std::string> entries() const {
        std::vector<std::string> names;
        for (const auto& entry : fs::directory_iterator(path_))
            names.push_back(entry.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }

private:
    fs::path path_;
};

// An image whose value at each position is code(index) / maxCode, so every value is exactly representable.
Image makeCodedImage(int width, int height, int channels, Precision precision, int maxCode) {
    Image image(width, height, channels, ColorSpace::Srgb, precision);
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
        image.pixels[i] = static_cast<float>((i * 7919u + 13u) % static_cast<std::size_t>(maxCode + 1)) /
                          static_cast<float>(maxCode);
    return image;
}

// Writes `values` (interleaved, `type` elements) straight through OpenImageIO, bypassing texgraph's writer.
void writeWithOiio(const fs::path& path, int width, int height, int channels, OIIO::TypeDesc type,
                   const void* values, OIIO::TypeDesc fileType, int jpegQuality = 0) {
    auto output = OIIO::ImageOutput::create(path.string());
    ASSERT_TRUE(output) << OIIO::geterror();
    OIIO::ImageSpec spec(width, height, channels, fileType);
    if (jpegQuality > 0) spec.attribute("Compression", "jpeg:" + std::to_string(jpegQuality));
    ASSERT_TRUE(output->open(path.string(), spec)) << output->geterror();
    ASSERT_TRUE(output->write_image(type, values)) << output->geterror();
    ASSERT_TRUE(output->close()) << output->geterror();
}

void expectSamePixels(const Image& expected, const Image& actual) {
    ASSERT_EQ(expected.width, actual.width);
    ASSERT_EQ(expected.height, actual.height);
    ASSERT_EQ(expected.channels, actual.channels);
    ASSERT_EQ(expected.pixels.size(), actual.pixels.size());
    for (std::size_t i = 0; i < expected.pixels.size(); ++i)
        ASSERT_EQ(expected.pixels[i], actual.pixels[i]) << "at value index " << i;
}

std::string messageOf(const std::function<void()>& action) {
    try {
        action();
    } catch (const Error& error) {
        return error.what();
    }
    ADD_FAILURE() << "expected texgraph::Error";
    return {};
}

} // namespace

// ---- round trips through texgraph's own writer
// -------------------------------------------------------------

TEST(ImageIoRoundTrip, Png8BitIsExact) {
    ScratchDirectory dir;
    Image image = makeCodedImage(17, 9, 4, Precision::U8, 255);
    image.at(3, 2, 3) = 0.0f; // colour under zero alpha must survive (no premultiplication)
    image.at(3, 2, 0) = 200.0f / 255.0f;
    texgraph::writeImage(dir / "rgba8.png", image);
    const Image read = texgraph::readImage(dir / "rgba8.png", ColorSpace::Srgb);
    EXPECT_EQ(read.precision, Precision::U8);
    EXPECT_EQ(read.colorSpace, ColorSpace::Srgb);
    expectSamePixels(image, read);
}

TEST(ImageIoRoundTrip, Png16BitIsExact) {
    ScratchDirectory dir;
    Image image = makeCodedImage(11, 6, 3, Precision::U16, 65535);
    image.at(0, 0, 0) = 1.0f / 65535.0f; // a value no 8-bit file could hold
    texgraph::writeImage(dir / "rgb16.png", image);
    const Image read = texgraph::readImage(dir / "rgb16.png", ColorSpace::Linear);
    EXPECT_EQ(read.precision, Precision::U16);
    EXPECT_EQ(read.colorSpace, ColorSpace::Linear);
    expectSamePixels(image, read);
}

TEST(ImageIoRoundTrip, PngGreyAndGreyAlphaKeepTheirChannels) {
    ScratchDirectory dir;
    for (int channels : {1, 2}) {
        const Image image = makeCodedImage(5, 4, channels, Precision::U8, 255);
        const fs::path path = dir / ("grey" + std::to_string(channels) + ".png");
        texgraph::writeImage(path, image);
        expectSamePixels(image, texgraph::readImage(path, ColorSpace::Linear));
    }
}

TEST(ImageIoRoundTrip, PngEncodingRoundsAndClamps) {
    ScratchDirectory dir;
    Image image(5, 1, 1, ColorSpace::Linear, Precision::U8);
    image.pixels = {0.5f, 1.4f / 255.0f, 1.6f / 255.0f, 2.0f, -1.0f};
    texgraph::writeImage(dir / "rounding.png", image);
    const Image read = texgraph::readImage(dir / "rounding.png", ColorSpace::Linear);
    ASSERT_EQ(read.pixels.size(), 5u);
    EXPECT_EQ(read.pixels[0], 128.0f / 255.0f); // 127.5 rounds up
    EXPECT_EQ(read.pixels[1], 1.0f / 255.0f);
    EXPECT_EQ(read.pixels[2], 2.0f / 255.0f);
    EXPECT_EQ(read.pixels[3], 1.0f);
    EXPECT_EQ(read.pixels[4], 0.0f);
}

TEST(ImageIoRoundTrip, ExrHalfIsExactForHalfValues) {
    ScratchDirectory dir;
    Image image(6, 3, 4, ColorSpace::Linear, Precision::F16);
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
        image.pixels[i] = static_cast<float>(i) * 0.37f - 2.0f + static_cast<float>(i * i) * 11.1f;
    texgraph::quantizeToPrecision(image); // now every value is a half
    texgraph::writeImage(dir / "half.exr", image);
    const Image read = texgraph::readImage(dir / "half.exr", ColorSpace::Linear);
    EXPECT_EQ(read.precision, Precision::F16);
    expectSamePixels(image, read);
}

TEST(ImageIoRoundTrip, ExrFloatIsExact) {
    ScratchDirectory dir;
    for (int channels : {1, 2, 3, 4}) {
        Image image(7, 5, channels, ColorSpace::Linear, Precision::F32);
        for (std::size_t i = 0; i < image.pixels.size(); ++i)
            image.pixels[i] = std::sin(static_cast<float>(i) * 1.234f) * 1000.0f + 1e-7f;
        const fs::path path = dir / ("float" + std::to_string(channels) + ".exr");
        texgraph::writeImage(path, image);
        const Image read = texgraph::readImage(path, ColorSpace::Linear);
        EXPECT_EQ(read.precision, Precision::F32);
        expectSamePixels(image, read);
    }
}

TEST(ImageIoRoundTrip, ExtensionIsCaseInsensitive) {
    ScratchDirectory dir;
    const Image image = makeCodedImage(3, 3, 3, Precision::U8, 255);
    texgraph::writeImage(dir / "upper.PNG", image);
    expectSamePixels(image, texgraph::readImage(dir / "upper.PNG", ColorSpace::Srgb));
}

// ---- reading files written by OpenImageIO directly
// ----------------------------------------------------------

TEST(ImageIoRead, Tiff8Bit) {
    ScratchDirectory dir;
    const std::vector<std::uint8_t> codes{0, 1, 127, 128, 254, 255};
    writeWithOiio(dir / "u8.tif", 3, 2, 1, OIIO::TypeDesc::UINT8, codes.data(), OIIO::TypeDesc::UINT8);
    const Image image = texgraph::readImage(dir / "u8.tif", ColorSpace::Linear);
    ASSERT_EQ(image.width, 3);
    ASSERT_EQ(image.height, 2);
    ASSERT_EQ(image.channels, 1);
    EXPECT_EQ(image.precision, Precision::U8);
    for (std::size_t i = 0; i < codes.size(); ++i)
        EXPECT_EQ(image.pixels[i], codes[i] / 255.0f);
}

TEST(ImageIoRead, Tiff16Bit) {
    ScratchDirectory dir;
    const std::vector<std::uint16_t> codes{0, 1, 255, 256, 32768, 65534, 65535, 12345, 54321};
    writeWithOiio(dir / "u16.tif", 3, 1, 3, OIIO::TypeDesc::UINT16, codes.data(), OIIO::TypeDesc::UINT16);
    writeWithOiio(dir / "u16b.tif", 1, 3, 3, OIIO::TypeDesc::UINT16, codes.data(), OIIO::TypeDesc::UINT16);
    for (const char* name : {"u16.tif", "u16b.tif"}) {
        const Image image = texgraph::readImage(dir / name, ColorSpace::Linear);
        EXPECT_EQ(image.precision, Precision::U16);
        ASSERT_EQ(image.channels, 3);
        ASSERT_EQ(image.pixels.size(), codes.size());
        for (std::size_t i = 0; i < codes.size(); ++i)
            EXPECT_EQ(image.pixels[i], codes[i] / 65535.0f);
    }
    EXPECT_EQ(texgraph::readImage(dir / "u16b.tif", ColorSpace::Linear).height, 3);
}

TEST(ImageIoRead, TiffFloat) {
    ScratchDirectory dir;
    const std::vector<float> values{-1.5f, 0.0f, 0.25f, 1.0f, 3.75f, 1e6f, 1e-6f, 0.1f};
    writeWithOiio(dir / "f32.tif", 2, 2, 2, OIIO::TypeDesc::FLOAT, values.data(), OIIO::TypeDesc::FLOAT);
    const Image image = texgraph::readImage(dir / "f32.tif", ColorSpace::Linear);
    EXPECT_EQ(image.precision, Precision::F32);
    ASSERT_EQ(image.channels, 2);
    ASSERT_EQ(image.pixels.size(), values.size());
    for (std::size_t i = 0; i < values.size(); ++i)
        EXPECT_EQ(image.pixels[i], values[i]);
}

TEST(ImageIoRead, JpegApproximately) {
    ScratchDirectory dir;
    constexpr int width = 32, height = 16;
    std::vector<std::uint8_t> codes;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 3; ++c)
                codes.push_back(static_cast<std::uint8_t>(40 + x * 4 + y * 2 + c * 20));
    writeWithOiio(dir / "smooth.jpg", width, height, 3, OIIO::TypeDesc::UINT8, codes.data(),
                  OIIO::TypeDesc::UINT8, 100);
    const Image image = texgraph::readImage(dir / "smooth.jpg", ColorSpace::Srgb);
    ASSERT_EQ(image.width, width);
    ASSERT_EQ(image.height, height);
    ASSERT_EQ(image.channels, 3);
    EXPECT_EQ(image.precision, Precision::U8);
    for (std::size_t i = 0; i < codes.size(); ++i)
        ASSERT_NEAR(image.pixels[i], codes[i] / 255.0f, 4.0f / 255.0f) << "at value index " << i;
}

TEST(ImageIoRead, RadianceHdr) {
    ScratchDirectory dir;
    // Shared-exponent RGBE keeps 8 mantissa bits, so values are compared with a relative tolerance.
    const std::vector<float> values{0.5f, 0.25f, 0.125f, 16.0f, 8.0f,  2.0f,
                                    1.0f, 1.0f,  1.0f,   3.0f,  0.75f, 0.0f};
    writeWithOiio(dir / "sky.hdr", 2, 2, 3, OIIO::TypeDesc::FLOAT, values.data(), OIIO::TypeDesc::FLOAT);
    const Image image = texgraph::readImage(dir / "sky.hdr", ColorSpace::Linear);
    ASSERT_EQ(image.width, 2);
    ASSERT_EQ(image.height, 2);
    ASSERT_EQ(image.channels, 3);
    EXPECT_EQ(image.precision, Precision::F32);
    for (std::size_t i = 0; i < values.size(); ++i)
        EXPECT_NEAR(image.pixels[i], values[i], values[i] * 0.01f + 1e-3f) << "at value index " << i;
}

// ---- real assets
// --------------------------------------------------------------------------------------------

namespace {
const fs::path sharedDirectory{TEXGRAPH_SHARED_DIR};
}

#define TEXGRAPH_REQUIRE_SHARED_ASSET(relativePath)                                                          \
    if (!fs::exists(sharedDirectory / (relativePath)))                                                       \
    GTEST_SKIP() << "shared asset " << (relativePath) << " not found under " << sharedDirectory.string()     \
                 << " (the shared/ folder is not part of the repository)"

TEST(ImageIoSharedAssets, VeniceSunsetHdr) {
    const std::string asset = "assets/envmaps/venice_sunset_1k/venice_sunset_1k.hdr";
    TEXGRAPH_REQUIRE_SHARED_ASSET(asset);
    const Image image = texgraph::readImage(sharedDirectory / asset, ColorSpace::Linear);
    EXPECT_EQ(image.width, 1024);
    EXPECT_EQ(image.height, 512);
    EXPECT_EQ(image.channels, 3);
    EXPECT_EQ(image.precision, Precision::F32);
    float brightest = 0.0f;
    for (float v : image.pixels) {
        ASSERT_TRUE(std::isfinite(v));
        ASSERT_GE(v, 0.0f);
        brightest = std::max(brightest, v);
    }
    EXPECT_GT(brightest, 1.0f) << "an HDR environment should hold values above 1";
}

TEST(ImageIoSharedAssets, CubeFacePng) {
    const std::string asset = "assets/envmaps/industrial_pipe_and_valve_01_cube/px.png";
    TEXGRAPH_REQUIRE_SHARED_ASSET(asset);
    const Image image = texgraph::readImage(sharedDirectory / asset, ColorSpace::Srgb);
    EXPECT_EQ(image.width, 512);
    EXPECT_EQ(image.height, 512);
    EXPECT_EQ(image.channels, 3);
    EXPECT_EQ(image.precision, Precision::U8);
    float lowest = 1.0f, highest = 0.0f;
    for (float v : image.pixels) {
        ASSERT_EQ(v, std::round(v * 255.0f) / 255.0f) << "8-bit values are whole codes";
        lowest = std::min(lowest, v);
        highest = std::max(highest, v);
    }
    EXPECT_LT(lowest, highest) << "a photograph is not flat";
}

TEST(ImageIoSharedAssets, GltfBaseColourJpeg) {
    const std::string asset = "assets/models/AlphaBlendModeTest/glTF/MatBed_baseColor.jpg";
    TEXGRAPH_REQUIRE_SHARED_ASSET(asset);
    const Image image = texgraph::readImage(sharedDirectory / asset, ColorSpace::Srgb);
    EXPECT_EQ(image.width, 2048);
    EXPECT_EQ(image.height, 2048);
    EXPECT_EQ(image.channels, 3);
    EXPECT_EQ(image.precision, Precision::U8);
    EXPECT_EQ(image.colorSpace, ColorSpace::Srgb);
    double sum = 0.0;
    for (float v : image.pixels)
        sum += v;
    const double mean = sum / static_cast<double>(image.pixels.size());
    EXPECT_GT(mean, 0.02);
    EXPECT_LT(mean, 0.98);
}

// ---- errors
// -------------------------------------------------------------------------------------------------

TEST(ImageIoErrors, MissingFileNamesThePath) {
    ScratchDirectory dir;
    const fs::path missing = dir / "does-not-exist.png";
    const std::string message = messageOf([&] { texgraph::readImage(missing, ColorSpace::Srgb); });
    EXPECT_NE(message.find(missing.string()), std::string::npos) << message;
    EXPECT_GT(message.size(), missing.string().size() + 2) << "OpenImageIO's reason should follow the path";
}

TEST(ImageIoErrors, CorruptFileNamesThePath) {
    ScratchDirectory dir;
    const fs::path corrupt = dir / "x.png";
    {
        std::ofstream garbage(corrupt, std::ios::binary);
        for (int i = 0; i < 300; ++i)
            garbage.put(static_cast<char>((i * 37 + 11) % 256));
    }
    const std::string message = messageOf([&] { texgraph::readImage(corrupt, ColorSpace::Srgb); });
    EXPECT_NE(message.find(corrupt.string()), std::string::npos) << message;
    EXPECT_GT(message.size(), corrupt.string().size() + 2) << "OpenImageIO's reason should follow the path";
}

TEST(ImageIoErrors, TruncatedPngNamesThePath) {
    ScratchDirectory dir;
    const fs::path path = dir / "truncated.png";
    texgraph::writeImage(path, makeCodedImage(64, 64, 4, Precision::U8, 255));
    fs::resize_file(path, fs::file_size(path) / 2);
    const std::string message = messageOf([&] { texgraph::readImage(path, ColorSpace::Srgb); });
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
}

TEST(ImageIoErrors, UnsupportedExtensionThrowsAndWritesNothing) {
    ScratchDirectory dir;
    const Image image = makeCodedImage(2, 2, 3, Precision::U8, 255);
    for (const char* name : {"picture.jpg", "picture.tif", "picture", "picture.png.bak"}) {
        const std::string message = messageOf([&] { texgraph::writeImage(dir / name, image); });
        EXPECT_NE(message.find(name), std::string::npos) << message;
    }
    EXPECT_TRUE(dir.entries().empty());
}

TEST(ImageIoErrors, EmptyImageIsNotWritten) {
    ScratchDirectory dir;
    EXPECT_THROW(texgraph::writeImage(dir / "empty.png", Image{}), Error);
    EXPECT_TRUE(dir.entries().empty());
}

TEST(ImageIoErrors, FailedWriteLeavesNoFileAndNoTemporary) {
    ScratchDirectory dir;
    { std::ofstream(dir / "plain-file") << "not a directory"; }
    const fs::path impossible = dir / "plain-file" / "out.png";
    const std::string message =
        messageOf([&] { texgraph::writeImage(impossible, makeCodedImage(4, 4, 4, Precision::U8, 255)); });
    EXPECT_NE(message.find(impossible.string()), std::string::npos) << message;
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"plain-file"});
}

TEST(ImageIoErrors, FailedRenameLeavesNoTemporary) {
    ScratchDirectory dir;
    // A non-empty directory where the output should go: the data is written, but rename() must fail.
    fs::create_directories(dir / "occupied.png" / "child");
    EXPECT_THROW(texgraph::writeImage(dir / "occupied.png", makeCodedImage(4, 4, 4, Precision::U8, 255)),
                 Error);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"occupied.png"});
    EXPECT_TRUE(fs::is_directory(dir / "occupied.png"));
}

// ---- atomic writes
// ------------------------------------------------------------------------------------------

TEST(ImageIoAtomicWrite, LeavesOnlyTheOutput) {
    ScratchDirectory dir;
    texgraph::writeImage(dir / "a.png", makeCodedImage(8, 8, 4, Precision::U8, 255));
    texgraph::writeImage(dir / "b.exr", makeCodedImage(8, 8, 4, Precision::F32, 255));
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"a.png", "b.exr"}));
}

TEST(ImageIoAtomicWrite, OverwriteReplacesTheWholeFile) {
    ScratchDirectory dir;
    const fs::path path = dir / "replaced.png";
    texgraph::writeImage(path, makeCodedImage(200, 150, 4, Precision::U16, 65535));
    const Image small = makeCodedImage(3, 2, 1, Precision::U8, 255);
    texgraph::writeImage(path, small);
    const Image read = texgraph::readImage(path, ColorSpace::Linear);
    EXPECT_EQ(read.precision, Precision::U8);
    expectSamePixels(small, read);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"replaced.png"});
}

TEST(ImageIoAtomicWrite, CreatesMissingParentDirectories) {
    ScratchDirectory dir;
    const fs::path path = dir / "nested" / "deeper" / "out.exr";
    const Image image = makeCodedImage(2, 2, 2, Precision::F32, 1000);
    texgraph::writeImage(path, image);
    expectSamePixels(image, texgraph::readImage(path, ColorSpace::Linear));
}

// ---- precision and transfer functions
// -----------------------------------------------------------------------

namespace {
float quantized(float value, Precision precision) {
    Image image(1, 1, 1, ColorSpace::Linear, precision);
    image.pixels[0] = value;
    texgraph::quantizeToPrecision(image);
    return image.pixels[0];
}
} // namespace

TEST(ImagePrecision, UnsignedFormatsRoundAndClamp) {
    EXPECT_EQ(quantized(0.5f, Precision::U8), 128.0f / 255.0f);
    EXPECT_EQ(quantized(0.49f / 255.0f, Precision::U8), 0.0f);
    EXPECT_EQ(quantized(0.51f / 255.0f, Precision::U8), 1.0f / 255.0f);
    EXPECT_EQ(quantized(1.7f, Precision::U8), 1.0f);
    EXPECT_EQ(quantized(-0.2f, Precision::U8), 0.0f);
    EXPECT_EQ(quantized(100.6f / 65535.0f, Precision::U16), 101.0f / 65535.0f);
    EXPECT_EQ(quantized(2.0f, Precision::U16), 1.0f);
    EXPECT_EQ(quantized(-2.0f, Precision::U16), 0.0f);
}

TEST(ImagePrecision, HalfRoundsToNearestEven) {
    EXPECT_EQ(quantized(1.0f / 3.0f, Precision::F16), 0.333251953125f);
    EXPECT_EQ(quantized(1.0f + std::ldexp(1.0f, -11), Precision::F16), 1.0f); // tie, to even
    EXPECT_EQ(quantized(1.0f + 3.0f * std::ldexp(1.0f, -11), Precision::F16), 1.0f + std::ldexp(1.0f, -9));
    EXPECT_EQ(quantized(-2.0009f, Precision::F16), -2.0f);
    EXPECT_EQ(quantized(65519.0f, Precision::F16), 65504.0f);
    EXPECT_EQ(quantized(65520.0f, Precision::F16), std::numeric_limits<float>::infinity());
    EXPECT_EQ(quantized(-1e9f, Precision::F16), -std::numeric_limits<float>::infinity());
    // Subnormal halves are multiples of 2^-24; half of that ties to zero, one and a half to two quanta.
    EXPECT_EQ(quantized(std::ldexp(1.0f, -25), Precision::F16), 0.0f);
    EXPECT_EQ(quantized(3.0f * std::ldexp(1.0f, -25), Precision::F16), std::ldexp(1.0f, -23));
    EXPECT_EQ(quantized(5.3f * std::ldexp(1.0f, -24), Precision::F16), 5.0f * std::ldexp(1.0f, -24));
}

TEST(ImagePrecision, Float32IsUnchanged) {
    EXPECT_EQ(quantized(0.123456789f, Precision::F32), 0.123456789f);
    EXPECT_EQ(quantized(-7e30f, Precision::F32), -7e30f);
}

TEST(ImagePrecision, SrgbTransferFunctions) {
    EXPECT_EQ(texgraph::srgbToLinear(0.0f), 0.0f);
    EXPECT_NEAR(texgraph::srgbToLinear(1.0f), 1.0f, 1e-6f);
    EXPECT_NEAR(texgraph::srgbToLinear(0.04f), 0.04f / 12.92f, 1e-7f);    // linear segment
    EXPECT_NEAR(texgraph::srgbToLinear(188.0f / 255.0f), 0.5029f, 1e-4f); // power segment
    EXPECT_NEAR(texgraph::linearToSrgb(0.5f), 0.735357f, 1e-5f);
    EXPECT_NEAR(texgraph::linearToSrgb(0.002f), 0.002f * 12.92f, 1e-7f);
    for (int code = 0; code <= 255; ++code) {
        const float encoded = static_cast<float>(code) / 255.0f;
        EXPECT_NEAR(texgraph::linearToSrgb(texgraph::srgbToLinear(encoded)), encoded, 1e-5f) << code;
    }
}
