// EXT_meshopt_compression decoded with meshoptimizer (Debian's libmeshoptimizer): each compressed view's
// source bytes decoded by its mode, its filter applied, and the result written where the view's own
// buffer range is (the fallback buffer, given zeros by the pre-pass where the file has no data for it).
#include "gltf/gltf_meshopt.hpp"

#include "texgraph/error.hpp"

#include <meshoptimizer.h>
#include <vector>

namespace texgraph {
namespace {

std::size_t whole(const tinygltf::Value& object, const char* key, const std::string& at,
                  bool required = true) {
    const auto& value = object.Get(key);
    if (!value.IsNumber()) {
        if (!required) return 0;
        throw Error(at + "." + key + ": expected a number");
    }
    const double number = value.GetNumberAsDouble();
    if (number < 0 || number > 4e9 || number != static_cast<double>(static_cast<std::size_t>(number)))
        throw Error(at + "." + key + ": expected a whole number, got " + std::to_string(number));
    return static_cast<std::size_t>(number);
}

std::string text(const tinygltf::Value& object, const char* key, const char* fallback) {
    const auto& value = object.Get(key);
    return value.IsString() ? value.Get<std::string>() : fallback;
}

} // namespace

void decodeMeshoptViews(tinygltf::Model& model, const std::string& source) {
    for (std::size_t v = 0; v < model.bufferViews.size(); ++v) {
        tinygltf::BufferView& view = model.bufferViews[v];
        const auto found = view.extensions.find("EXT_meshopt_compression");
        if (found == view.extensions.end()) continue;
        const std::string at =
            source + ": bufferViews[" + std::to_string(v) + "].extensions.EXT_meshopt_compression";
        const tinygltf::Value& extension = found->second;
        if (!extension.IsObject()) throw Error(at + ": expected an object");
        const std::size_t bufferIndex = whole(extension, "buffer", at);
        const std::size_t offset = whole(extension, "byteOffset", at, false);
        const std::size_t length = whole(extension, "byteLength", at);
        const std::size_t stride = whole(extension, "byteStride", at);
        const std::size_t count = whole(extension, "count", at);
        const std::string mode = text(extension, "mode", "");
        const std::string filter = text(extension, "filter", "NONE");
        if (bufferIndex >= model.buffers.size())
            throw Error(at + ".buffer: buffer " + std::to_string(bufferIndex) + " does not exist");
        const auto& compressed = model.buffers[bufferIndex].data;
        if (offset > compressed.size() || length > compressed.size() - offset)
            throw Error(at + ": bytes " + std::to_string(offset) + " to " + std::to_string(offset + length) +
                        " reach past the end of buffer " + std::to_string(bufferIndex) + " (" +
                        std::to_string(compressed.size()) + " bytes)");
        if (stride == 0 || stride > 256 || count > (std::size_t{1} << 28))
            throw Error(at + ": byteStride " + std::to_string(stride) + " and count " +
                        std::to_string(count) + " are out of range");
        const std::size_t size = stride * count;
        if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size())
            throw Error(at + ": the view's buffer " + std::to_string(view.buffer) + " does not exist");
        auto& target = model.buffers[static_cast<std::size_t>(view.buffer)].data;
        if (view.byteOffset > target.size() || size > target.size() - view.byteOffset ||
            size > view.byteLength)
            throw Error(at + ": " + std::to_string(count) + " elements of " + std::to_string(stride) +
                        " bytes do not fit the view (" + std::to_string(view.byteLength) + " bytes)");
        std::vector<unsigned char> decoded(size);
        const unsigned char* bytes = compressed.data() + offset;
        int result = -1;
        if (mode == "ATTRIBUTES") {
            if (stride % 4 != 0) throw Error(at + ".byteStride: ATTRIBUTES need a multiple of 4");
            result = meshopt_decodeVertexBuffer(decoded.data(), count, stride, bytes, length);
        } else if (mode == "TRIANGLES" || mode == "INDICES") {
            if (stride != 2 && stride != 4) throw Error(at + ".byteStride: indices are 2 or 4 bytes");
            if (mode == "TRIANGLES" && count % 3 != 0)
                throw Error(at + ".count: TRIANGLES need whole triangles");
            result = mode == "TRIANGLES"
                         ? meshopt_decodeIndexBuffer(decoded.data(), count, stride, bytes, length)
                         : meshopt_decodeIndexSequence(decoded.data(), count, stride, bytes, length);
        } else {
            throw Error(at + ".mode: \"" + mode + "\" is not ATTRIBUTES, TRIANGLES or INDICES");
        }
        if (result != 0)
            throw Error(at + ": meshoptimizer cannot decode it (error " + std::to_string(result) + ")");
        if (filter == "OCTAHEDRAL") {
            if (stride != 4 && stride != 8) throw Error(at + ".filter: OCTAHEDRAL needs a stride of 4 or 8");
            meshopt_decodeFilterOct(decoded.data(), count, stride);
        } else if (filter == "QUATERNION") {
            if (stride != 8) throw Error(at + ".filter: QUATERNION needs a stride of 8");
            meshopt_decodeFilterQuat(decoded.data(), count, stride);
        } else if (filter == "EXPONENTIAL") {
            if (stride % 4 != 0) throw Error(at + ".filter: EXPONENTIAL needs a multiple of 4");
            meshopt_decodeFilterExp(decoded.data(), count, stride);
        } else if (filter != "NONE") {
            throw Error(at + ".filter: \"" + filter +
                        "\" is not NONE, OCTAHEDRAL, QUATERNION or EXPONENTIAL");
        }
        std::copy(decoded.begin(), decoded.end(),
                  target.begin() + static_cast<std::ptrdiff_t>(view.byteOffset));
        // The view now holds plain data: later readers take its stride from the view itself.
        if (view.byteStride == 0 && mode == "ATTRIBUTES") view.byteStride = stride;
    }
}

} // namespace texgraph
