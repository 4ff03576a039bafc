// Posing a glTF scene at a time: keyframes sampled as glTF 2.0's appendix C interpolates them, the node
// hierarchy's world matrices, and skinned and morphed meshes made again from their rest vertices (on the
// CPU, in double precision per vertex: the result is the same whatever draws it).
#include "texgraph/view_scene.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>

namespace texgraph {
namespace {

glm::dquat quatAt(const float* v) {
    return glm::dquat(v[3], v[0], v[1], v[2]); // glTF stores (x, y, z, w)
}

// Spherical linear interpolation along the shorter arc (appendix C's slerp); nearly equal rotations are
// interpolated linearly, where the sine in the denominator loses its precision.
glm::dquat slerp(glm::dquat a, glm::dquat b, double u) {
    double d = glm::dot(a, b);
    if (d < 0.0) b = -b, d = -d;
    if (d > 0.9995) return glm::normalize(a * (1.0 - u) + b * u);
    const double angle = std::acos(d);
    const double s = std::sin(angle);
    return a * (std::sin((1.0 - u) * angle) / s) + b * (std::sin(u * angle) / s);
}

// T * R * S, in the order of operations loading uses for the rest transform (gltf_scene.cpp's localMatrix),
// so that a scene at rest has the very matrices it was loaded with.
glm::dmat4 localOf(const ViewNode& node, const glm::dvec3& t, const glm::dquat& r, const glm::dvec3& s) {
    if (node.matrix) return *node.matrix;
    glm::dmat4 matrix = glm::translate(glm::dmat4(1.0), t);
    matrix *= glm::mat4_cast(r);
    return glm::scale(matrix, s);
}

struct NodePose {
    glm::dvec3 translation, scale;
    glm::dquat rotation;
    std::vector<float> weights;
};

// The flat normal of every triangle, on its three own vertices (a mesh without NORMAL has one vertex per
// corner), zero for a triangle without area as at load.
void flatNormals(MeshData& mesh) {
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        Vertex& a = mesh.vertices[mesh.indices[t]];
        Vertex& b = mesh.vertices[mesh.indices[t + 1]];
        Vertex& c = mesh.vertices[mesh.indices[t + 2]];
        const glm::dvec3 n =
            glm::cross(glm::dvec3(b.position - a.position), glm::dvec3(c.position - a.position));
        const double length = glm::length(n);
        const glm::vec3 normal = length > 0.0 ? glm::vec3(n / length) : glm::vec3(0.0f);
        a.normal = b.normal = c.normal = normal;
    }
}

glm::vec3 unit(const glm::dvec3& v, const glm::vec3& fallback) {
    const double length = glm::length(v);
    return length > 0.0 ? glm::vec3(v / length) : fallback;
}

void deform(ViewPrimitive& primitive, const ViewScene& scene, const std::vector<float>& weights) {
    const PrimitiveDeformation& d = *primitive.deformation;
    std::vector<glm::dmat4> jointMatrices;
    if (d.skin >= 0) {
        const ViewSkin& skin = scene.skins[static_cast<std::size_t>(d.skin)];
        for (std::size_t j = 0; j < skin.joints.size(); ++j)
            jointMatrices.push_back(scene.nodes[static_cast<std::size_t>(skin.joints[j])].world *
                                    skin.inverseBind[j]);
    }
    for (std::size_t v = 0; v < d.rest.size(); ++v) {
        const std::uint32_t s = d.source[v];
        const Vertex& rest = d.rest[v];
        glm::dvec3 position(rest.position), normal(rest.normal), tangent(rest.tangent);
        for (std::size_t k = 0; k < d.targets.size() && k < weights.size(); ++k) {
            const MorphTarget& target = d.targets[k];
            const double w = weights[k];
            if (w == 0.0) continue;
            if (!target.position.empty()) position += w * glm::dvec3(target.position[s]);
            if (!target.normal.empty()) normal += w * glm::dvec3(target.normal[s]);
            if (!target.tangent.empty()) tangent += w * glm::dvec3(target.tangent[s]);
        }
        if (d.skin >= 0) {
            glm::dmat4 skinMatrix(0.0);
            const std::size_t first =
                static_cast<std::size_t>(s) * static_cast<std::size_t>(d.influencesPerVertex);
            for (int i = 0; i < d.influencesPerVertex; ++i)
                if (const float w = d.weights[first + static_cast<std::size_t>(i)]; w != 0.0f)
                    skinMatrix +=
                        static_cast<double>(w) * jointMatrices[d.joints[first + static_cast<std::size_t>(i)]];
            const glm::dmat3 linear(skinMatrix);
            const double determinant = glm::determinant(linear);
            const glm::dmat3 normalMatrix =
                determinant != 0.0 ? glm::transpose(glm::inverse(linear)) : glm::dmat3(0.0);
            position = glm::dvec3(skinMatrix * glm::dvec4(position, 1.0));
            normal = normalMatrix * normal;
            tangent = linear * tangent;
        }
        Vertex& out = primitive.mesh.vertices[v];
        out = rest;
        out.position = glm::vec3(position);
        out.normal = unit(normal, rest.normal);
        out.tangent = glm::vec4(unit(tangent, glm::vec3(rest.tangent)), rest.tangent.w);
    }
    if (!primitive.hasNormals) flatNormals(primitive.mesh);
}

void updateBounds(ViewPrimitive& primitive, const glm::dmat4& world) {
    primitive.boundsMin = glm::vec3(std::numeric_limits<float>::max());
    primitive.boundsMax = glm::vec3(std::numeric_limits<float>::lowest());
    for (const std::uint32_t index : primitive.mesh.indices) {
        const glm::vec3 p(world * glm::dvec4(primitive.mesh.vertices[index].position, 1.0));
        primitive.boundsMin = glm::min(primitive.boundsMin, p);
        primitive.boundsMax = glm::max(primitive.boundsMax, p);
    }
}

} // namespace

std::vector<float> sampleAnimation(const AnimationSampler& sampler, double seconds, AnimationPath path) {
    const std::size_t width = static_cast<std::size_t>(sampler.width);
    const bool cubic = sampler.interpolation == Interpolation::CubicSpline;
    const std::size_t perKey = cubic ? 3 : 1;
    // The value of key k (a cubic spline's middle element).
    const auto value = [&](std::size_t k) {
        return sampler.values.data() + (k * perKey + (cubic ? 1 : 0)) * width;
    };
    const auto copy = [&](const float* v) { return std::vector<float>(v, v + width); };
    const auto& times = sampler.times;
    if (times.size() == 1 || seconds <= times.front()) return copy(value(0));
    if (seconds >= times.back()) return copy(value(times.size() - 1));
    const std::size_t k =
        static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), seconds) - times.begin()) - 1;
    const double delta = static_cast<double>(times[k + 1]) - times[k];
    if (sampler.interpolation == Interpolation::Step || delta <= 0.0) return copy(value(k));
    const double u = (seconds - times[k]) / delta;
    std::vector<float> result(width);
    if (!cubic) {
        if (path == AnimationPath::Rotation) {
            const glm::dquat q = slerp(quatAt(value(k)), quatAt(value(k + 1)), u);
            return {static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z),
                    static_cast<float>(q.w)};
        }
        for (std::size_t c = 0; c < width; ++c)
            result[c] = static_cast<float>((1.0 - u) * value(k)[c] + u * value(k + 1)[c]);
        return result;
    }
    // Hermite: p0, the out-tangent of k, p1 and the in-tangent of k + 1, tangents scaled by the interval.
    const float* outTangent = sampler.values.data() + (k * 3 + 2) * width;
    const float* inTangent = sampler.values.data() + ((k + 1) * 3) * width;
    const double u2 = u * u, u3 = u2 * u;
    for (std::size_t c = 0; c < width; ++c)
        result[c] = static_cast<float>(
            (2 * u3 - 3 * u2 + 1) * value(k)[c] + (u3 - 2 * u2 + u) * delta * outTangent[c] +
            (-2 * u3 + 3 * u2) * value(k + 1)[c] + (u3 - u2) * delta * inTangent[c]);
    if (path == AnimationPath::Rotation) {
        const glm::dquat q = glm::normalize(quatAt(result.data()));
        return {static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z),
                static_cast<float>(q.w)};
    }
    return result;
}

float ViewScene::animationEnd() const {
    float end = 0.0f;
    for (const auto& animation : animations)
        end = std::max(end, animation.end);
    return end;
}

void poseViewScene(ViewScene& scene, double seconds, int animation) {
    std::vector<NodePose> poses;
    poses.reserve(scene.nodes.size());
    for (const ViewNode& node : scene.nodes)
        poses.push_back({node.translation, node.scale, node.rotation, node.weights});
    for (int a = 0; a < static_cast<int>(scene.animations.size()); ++a) {
        if (animation != kAllAnimations && animation != a) continue;
        const ViewAnimation& played = scene.animations[static_cast<std::size_t>(a)];
        for (const AnimationChannel& channel : played.channels) {
            const std::vector<float> v = sampleAnimation(
                played.samplers[static_cast<std::size_t>(channel.sampler)], seconds, channel.path);
            NodePose& pose = poses[static_cast<std::size_t>(channel.node)];
            switch (channel.path) {
            case AnimationPath::Translation:
                pose.translation = glm::dvec3(v[0], v[1], v[2]);
                break;
            case AnimationPath::Rotation:
                pose.rotation = quatAt(v.data());
                break;
            case AnimationPath::Scale:
                pose.scale = glm::dvec3(v[0], v[1], v[2]);
                break;
            case AnimationPath::Weights:
                pose.weights = v;
                break;
            }
        }
    }
    for (const int n : scene.nodeOrder) {
        ViewNode& node = scene.nodes[static_cast<std::size_t>(n)];
        const NodePose& pose = poses[static_cast<std::size_t>(n)];
        const glm::dmat4 parent =
            node.parent >= 0 ? scene.nodes[static_cast<std::size_t>(node.parent)].world : glm::dmat4(1.0);
        node.world = parent * localOf(node, pose.translation, pose.rotation, pose.scale);
    }
    for (ViewLight& light : scene.lights) {
        const glm::dmat4& world = scene.nodes[static_cast<std::size_t>(light.node)].world;
        light.light.position = glm::vec3(world * glm::dvec4(0.0, 0.0, 0.0, 1.0));
        const glm::dvec3 direction = glm::dmat3(world) * glm::dvec3(0.0, 0.0, -1.0); // lights shine down -z
        if (glm::length(direction) > 0.0) light.light.direction = glm::vec3(glm::normalize(direction));
    }
    for (ViewCamera& camera : scene.cameras)
        if (camera.node >= 0)
            camera.world = glm::mat4(scene.nodes[static_cast<std::size_t>(camera.node)].world);
    if (scene.primitives.empty()) return;
    scene.boundsMin = glm::vec3(std::numeric_limits<float>::max());
    scene.boundsMax = glm::vec3(std::numeric_limits<float>::lowest());
    for (ViewPrimitive& primitive : scene.primitives) {
        const bool skinned = primitive.deformation && primitive.deformation->skin >= 0;
        const glm::dmat4 world = skinned || primitive.node < 0
                                     ? glm::dmat4(1.0)
                                     : scene.nodes[static_cast<std::size_t>(primitive.node)].world;
        primitive.world = glm::mat4(world);
        if (primitive.deformation)
            deform(primitive, scene,
                   primitive.node >= 0 ? poses[static_cast<std::size_t>(primitive.node)].weights
                                       : std::vector<float>{});
        updateBounds(primitive, world);
        scene.boundsMin = glm::min(scene.boundsMin, primitive.boundsMin);
        scene.boundsMax = glm::max(scene.boundsMax, primitive.boundsMax);
    }
}

} // namespace texgraph
