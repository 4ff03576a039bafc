#include "texgraph/displacement.hpp"

#include "texgraph/bump.hpp"
#include "texgraph/error.hpp"
#include "texgraph/texture_source_images.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <unordered_map>

namespace texgraph {
namespace {

int wrapped(int i, int size, Wrap wrap) {
    if (wrap == Wrap::Repeat) return ((i % size) + size) % size;
    if (wrap == Wrap::MirroredRepeat) {
        const int period = 2 * size;
        const int m = ((i % period) + period) % period;
        return m < size ? m : period - 1 - m;
    }
    return std::clamp(i, 0, size - 1);
}

// The vertex at barycentric weights (wa, wb, wc) of a triangle. A point on an edge has two non-zero weights,
// and a sum of two terms does not depend on their order: both triangles at the edge get the same bits.
Vertex blend(const std::array<const Vertex*, 3>& corner, const std::array<double, 3>& weight) {
    glm::dvec3 position(0.0), normal(0.0), du(0.0), dv(0.0);
    glm::dvec2 uv0(0.0), uv1(0.0);
    glm::dvec4 color(0.0), tangent(0.0);
    for (int k = 0; k < 3; ++k) {
        if (weight[k] == 0.0) continue;
        const Vertex& v = *corner[k];
        position += weight[k] * glm::dvec3(v.position);
        normal += weight[k] * glm::dvec3(v.normal);
        du += weight[k] * glm::dvec3(v.dPdu);
        dv += weight[k] * glm::dvec3(v.dPdv);
        uv0 += weight[k] * glm::dvec2(v.uv0);
        uv1 += weight[k] * glm::dvec2(v.uv1);
        color += weight[k] * glm::dvec4(v.color);
        tangent += weight[k] * glm::dvec4(v.tangent);
    }
    Vertex out;
    out.position = glm::vec3(position);
    out.normal = glm::vec3(normal);
    out.dPdu = glm::vec3(du);
    out.dPdv = glm::vec3(dv);
    out.uv0 = glm::vec2(uv0);
    out.uv1 = glm::vec2(uv1);
    out.color = glm::vec4(color);
    out.tangent = glm::vec4(glm::vec3(tangent), corner[0]->tangent.w);
    return out;
}

struct VertexKey {
    std::array<std::uint32_t, 5> bits; // position and uv0, bit for bit
    bool operator==(const VertexKey&) const = default;
};
struct VertexKeyHash {
    std::size_t operator()(const VertexKey& key) const {
        std::size_t h = 1469598103934665603ull;
        for (const std::uint32_t b : key.bits)
            h = (h ^ b) * 1099511628211ull;
        return h;
    }
};
VertexKey keyOf(const Vertex& v) {
    VertexKey key{};
    const float values[5] = {v.position.x, v.position.y, v.position.z, v.uv0.x, v.uv0.y};
    std::memcpy(key.bits.data(), values, sizeof values);
    return key;
}

} // namespace

HeightFunction bilinearHeight(const Image& image, Wrap wrapU, Wrap wrapV) {
    if (image.width < 1 || image.height < 1 || image.channels < 1) throw Error("bilinearHeight: empty image");
    return [image, wrapU, wrapV](double u, double v) {
        const double x = u * image.width - 0.5, y = v * image.height - 0.5;
        const double x0 = std::floor(x), y0 = std::floor(y);
        const double fx = x - x0, fy = y - y0;
        auto at = [&](double i, double j) {
            const float value = image.at(wrapped(static_cast<int>(i), image.width, wrapU),
                                         wrapped(static_cast<int>(j), image.height, wrapV), 0);
            return std::isnan(value) ? 0.0 : static_cast<double>(value);
        };
        return (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) +
               fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
    };
}

HeightFunction heightFunctionOf(const TextureSource& source, const SamplerDesc& sampler,
                                const std::filesystem::path& baseDir) {
    if (source.kind == TextureSource::Kind::Procedural &&
        source.procedural.kind == ProceduralKind::SineBumps) {
        const int cells = source.procedural.cells;
        return [cells](double u, double v) { return sineBumpsHeight(cells, u, v); };
    }
    return bilinearHeight(loadTextureSourceImage(source, baseDir), sampler.wrapU, sampler.wrapV);
}

MeshData displaceMesh(const MeshData& mesh, const HeightFunction& height,
                      const DisplacementOptions& options) {
    const int level = options.level;
    if (level < 1 || level > 256)
        throw Error("displaceMesh: level must be in [1, 256], got " + std::to_string(level));
    MeshData out;
    std::unordered_map<VertexKey, std::uint32_t, VertexKeyHash> shared;
    // One displaced position per undisplaced one: the two sides of a uv seam read the height at u = 0 and
    // u = 1, which may differ in the last bit, and must still meet.
    std::unordered_map<VertexKey, glm::vec3, VertexKeyHash> moved;
    auto emit = [&](Vertex vertex) {
        Vertex undisplaced = vertex;
        undisplaced.uv0 = glm::vec2(0.0f);
        const VertexKey where = keyOf(undisplaced);
        if (auto found = moved.find(where); found != moved.end()) {
            vertex.position = found->second;
        } else {
            // Moved along the unit normal; a vertex without a normal stays where it is.
            const glm::dvec3 n(vertex.normal);
            const double length = glm::length(n);
            const double h = height(vertex.uv0.x, vertex.uv0.y);
            if (length > 0.0 && std::isfinite(h))
                vertex.position = glm::vec3(glm::dvec3(vertex.position) + (options.scale * h / length) * n);
            moved.emplace(where, vertex.position);
        }
        const VertexKey key = keyOf(vertex);
        if (auto found = shared.find(key); found != shared.end()) return found->second;
        const auto index = static_cast<std::uint32_t>(out.vertices.size());
        out.vertices.push_back(vertex);
        shared.emplace(key, index);
        return index;
    };
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::array<std::uint32_t, 3> index{mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
        for (const std::uint32_t i : index)
            if (i >= mesh.vertices.size())
                throw Error("displaceMesh: index " + std::to_string(i) + " beyond the vertices");
        const std::array<const Vertex*, 3> corner{&mesh.vertices[index[0]], &mesh.vertices[index[1]],
                                                  &mesh.vertices[index[2]]};
        // Grid point (i, j): weights ((L - i - j) / L, i / L, j / L).
        std::vector<std::uint32_t> grid;
        auto at = [&](int i, int j) { return grid[static_cast<std::size_t>(j * (level + 1) + i)]; };
        grid.assign(static_cast<std::size_t>((level + 1) * (level + 1)), 0);
        for (int j = 0; j <= level; ++j)
            for (int i = 0; i + j <= level; ++i) {
                const std::array<double, 3> weight{static_cast<double>(level - i - j) / level,
                                                   static_cast<double>(i) / level,
                                                   static_cast<double>(j) / level};
                grid[static_cast<std::size_t>(j * (level + 1) + i)] = emit(blend(corner, weight));
            }
        for (int j = 0; j < level; ++j)
            for (int i = 0; i + j < level; ++i) {
                out.indices.insert(out.indices.end(), {at(i, j), at(i + 1, j), at(i, j + 1)});
                if (i + j + 1 < level)
                    out.indices.insert(out.indices.end(), {at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
            }
    }
    // Normals from the displaced triangles, area-weighted (the cross product's length is twice the area).
    std::vector<glm::dvec3> sum(out.vertices.size(), glm::dvec3(0.0));
    for (std::size_t t = 0; t + 2 < out.indices.size(); t += 3) {
        const glm::dvec3 a(out.vertices[out.indices[t]].position),
            b(out.vertices[out.indices[t + 1]].position), c(out.vertices[out.indices[t + 2]].position);
        const glm::dvec3 face = glm::cross(b - a, c - a);
        if (!std::isfinite(glm::dot(face, face))) continue;
        for (int k = 0; k < 3; ++k)
            sum[out.indices[t + static_cast<std::size_t>(k)]] += face;
    }
    for (std::size_t v = 0; v < out.vertices.size(); ++v) {
        const double length = glm::length(sum[v]);
        if (length > 0.0 && std::isfinite(length)) out.vertices[v].normal = glm::vec3(sum[v] / length);
    }
    computeSurfaceDerivatives(out, true);
    return out;
}

} // namespace texgraph
