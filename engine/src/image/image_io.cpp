// Reading and atomically writing image files through OpenImageIO.
#include "texgraph/image_io.hpp"

#include "texgraph/atomic_file.hpp"
#include "texgraph/error.hpp"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <string>
#include <system_error>
#include <vector>

namespace texgraph {

namespace {

// Images are at most four channels; extra channels (EXR layers, TIFF extra samples) are dropped.
constexpr int maxChannels = 4;

Precision precisionForFileFormat(OIIO::TypeDesc format) {
    switch (format.basetype) {
    case OIIO::TypeDesc::UINT8:
    case OIIO::TypeDesc::INT8:
        return Precision::U8;
    case OIIO::TypeDesc::UINT16:
    case OIIO::TypeDesc::INT16:
        return Precision::U16;
    case OIIO::TypeDesc::HALF:
        return Precision::F16;
    default: // FLOAT, DOUBLE and 32-bit integers: only F32 holds them without loss
        return Precision::F32;
    }
}

std::string describe(const std::filesystem::path& path, const std::string& what, const std::string& reason) {
    std::string message = path.string() + ": " + what;
    if (!reason.empty()) message += ": " + reason;
    return message;
}

std::string lowercaseExtension(const std::filesystem::path& path) {
    std::string extension = path.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return extension;
}

// NaN encodes as 0; the rest rounds to the nearest code, as quantizeToPrecision does.
template <typename Code>
std::vector<Code> encodeUnsigned(const std::vector<float>& values, float maxCode) {
    std::vector<Code> codes(values.size());
    std::transform(values.begin(), values.end(), codes.begin(), [maxCode](float v) {
        const float clamped = std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 1.0f);
        return static_cast<Code>(clamped * maxCode + 0.5f);
    });
    return codes;
}

// The file's format and the bytes to hand to OpenImageIO in that format.
struct EncodedPixels {
    OIIO::TypeDesc fileFormat;
    OIIO::TypeDesc bufferFormat;
    std::vector<std::uint8_t> u8;
    std::vector<std::uint16_t> u16;
    const Image* source = nullptr; // float data is passed straight from the image

    const void* data() const {
        if (!u8.empty()) return u8.data();
        if (!u16.empty()) return u16.data();
        return source->pixels.data();
    }
};

EncodedPixels encodeForFile(const Image& image, bool isPng) {
    EncodedPixels encoded;
    if (isPng && image.precision == Precision::U16) {
        encoded.u16 = encodeUnsigned<std::uint16_t>(image.pixels, 65535.0f);
        encoded.fileFormat = encoded.bufferFormat = OIIO::TypeDesc::UINT16;
    } else if (isPng) {
        encoded.u8 = encodeUnsigned<std::uint8_t>(image.pixels, 255.0f);
        encoded.fileFormat = encoded.bufferFormat = OIIO::TypeDesc::UINT8;
    } else {
        // OpenImageIO converts float to half itself (round to nearest), matching quantizeToPrecision.
        encoded.fileFormat = image.precision == Precision::F16 ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT;
        encoded.bufferFormat = OIIO::TypeDesc::FLOAT;
        encoded.source = &image;
    }
    return encoded;
}

// Channel names OpenImageIO's readers map back to the same order: grey "Y", grey+alpha "Y","A", then RGB(A).
std::vector<std::string> channelNames(int channels) {
    switch (channels) {
    case 1:
        return {"Y"};
    case 2:
        return {"Y", "A"};
    case 3:
        return {"R", "G", "B"};
    default:
        return {"R", "G", "B", "A"};
    }
}

OIIO::ImageSpec fileSpec(const Image& image, OIIO::TypeDesc fileFormat) {
    OIIO::ImageSpec spec(image.width, image.height, image.channels, fileFormat);
    spec.channelnames = channelNames(image.channels);
    spec.alpha_channel = (image.channels == 2 || image.channels == 4) ? image.channels - 1 : -1;
    // Our values are straight (unassociated) alpha, as PNG stores them; without this OpenImageIO would
    // divide colour by alpha on write.
    spec.attribute("oiio:UnassociatedAlpha", 1);
    if (image.colorSpace == ColorSpace::Srgb) spec.attribute("oiio:ColorSpace", "sRGB");
    return spec;
}

void writeFile(const std::filesystem::path& filePath, const std::filesystem::path& reportedPath,
               const Image& image, bool isPng) {
    const EncodedPixels encoded = encodeForFile(image, isPng);
    auto output = OIIO::ImageOutput::create(filePath.string());
    if (!output) throw Error(describe(reportedPath, "cannot create an image writer", OIIO::geterror()));
    if (!output->open(filePath.string(), fileSpec(image, encoded.fileFormat)))
        throw Error(describe(reportedPath, "cannot open for writing", output->geterror()));
    const bool written = output->write_image(encoded.bufferFormat, encoded.data());
    const std::string writeError = written ? std::string() : output->geterror();
    const bool closed = output->close();
    if (!written) throw Error(describe(reportedPath, "cannot write image", writeError));
    if (!closed) throw Error(describe(reportedPath, "cannot finish writing image", output->geterror()));
}

void checkWritable(const std::filesystem::path& path, const Image& image) {
    const bool shapeValid = image.width > 0 && image.height > 0 && image.channels >= 1 &&
                            image.channels <= maxChannels &&
                            image.pixels.size() == static_cast<std::size_t>(image.width) *
                                                       static_cast<std::size_t>(image.height) *
                                                       static_cast<std::size_t>(image.channels);
    if (!shapeValid)
        throw Error(describe(path, "cannot write image",
                             "empty image or pixel count does not match width x height x channels"));
}

constexpr std::uint64_t kMaxImagePixels = 16384ull * 16384ull;

// Integer files are read as their codes and divided here, so that values are exactly code/255.0f (or
// /65535.0f), the same floats quantizeToPrecision produces; OpenImageIO's own conversion can differ by an
// ulp.
template <typename Code>
bool readCodes(OIIO::ImageInput& input, OIIO::TypeDesc codeType, float maxCode, Image& image) {
    std::vector<Code> codes(image.pixels.size());
    if (!input.read_image(0, 0, 0, image.channels, codeType, codes.data())) return false;
    std::transform(codes.begin(), codes.end(), image.pixels.begin(),
                   [maxCode](Code code) { return static_cast<float>(code) / maxCode; });
    return true;
}

bool readPixels(OIIO::ImageInput& input, Image& image) {
    switch (image.precision) {
    case Precision::U8:
        return readCodes<std::uint8_t>(input, OIIO::TypeDesc::UINT8, 255.0f, image);
    case Precision::U16:
        return readCodes<std::uint16_t>(input, OIIO::TypeDesc::UINT16, 65535.0f, image);
    default:
        return input.read_image(0, 0, 0, image.channels, OIIO::TypeDesc::FLOAT, image.pixels.data());
    }
}

// Reads the whole of an opened input; `path` names it in messages.
Image readOpened(OIIO::ImageInput& input, const std::filesystem::path& path, ColorSpace colorSpace) {
    const OIIO::ImageSpec& spec = input.spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 || spec.depth > 1)
        throw Error(describe(path, "cannot read image", "unsupported dimensions or channel count"));
    // A header may claim any size; the pixels are allocated before they are read, so a size no texture
    // could have (the largest 2D image Vulkan devices take is 16384 x 16384) is refused first.
    const auto pixels = static_cast<std::uint64_t>(spec.width) * static_cast<std::uint64_t>(spec.height);
    if (pixels > kMaxImagePixels)
        throw Error(describe(path, "cannot read image",
                             "its header claims " + std::to_string(spec.width) + " x " +
                                 std::to_string(spec.height) + " pixels, more than the " +
                                 std::to_string(kMaxImagePixels) + " (16384 x 16384) texgraph reads"));

    Image image(spec.width, spec.height, std::min(spec.nchannels, maxChannels), colorSpace,
                precisionForFileFormat(spec.format));
    if (!readPixels(input, image)) throw Error(describe(path, "cannot read image", input.geterror()));
    input.close();
    return image;
}

} // namespace

Image readImage(const std::filesystem::path& path, ColorSpace colorSpace) {
    // Keep stored colour as it is in files with alpha; by default OpenImageIO would premultiply it.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto input = OIIO::ImageInput::open(path.string(), &config);
    if (!input) throw Error(describe(path, "cannot read image", OIIO::geterror()));
    return readOpened(*input, path, colorSpace);
}

Image decodeImage(std::span<const std::byte> encoded, const std::string& formatExtension,
                  const std::string& sourceName, ColorSpace colorSpace) {
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    // The reader reads from memory through a proxy. OpenImageIO 2.4's static open() with a proxy still
    // looks for a file of that name, so the reader is created for the format and given the proxy first.
    auto input = OIIO::ImageInput::create(formatExtension.substr(formatExtension.rfind('.') + 1));
    if (!input || !input->supports("ioproxy"))
        throw Error(describe(sourceName, "cannot decode image",
                             "no reader for " + formatExtension + " data in memory"));
    OIIO::Filesystem::IOMemReader memory(encoded.data(), encoded.size());
    input->set_ioproxy(&memory);
    OIIO::ImageSpec spec;
    if (!input->open("memory" + formatExtension, spec, config))
        throw Error(describe(sourceName, "cannot decode image", input->geterror()));
    return readOpened(*input, sourceName, colorSpace);
}

void writeImage(const std::filesystem::path& path, const Image& image) {
    const std::string extension = lowercaseExtension(path);
    if (extension != ".png" && extension != ".exr")
        throw Error(describe(path, "cannot write image", "unsupported extension (use .png or .exr)"));
    checkWritable(path, image);

    // A crash or a failed write leaves the previous file (or none), never a truncated one.
    replaceFileAtomically(path, [&](const std::filesystem::path& temporary) {
        writeFile(temporary, path, image, extension == ".png");
    });
}

} // namespace texgraph
