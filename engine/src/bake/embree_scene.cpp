#include "bake/embree_scene.hpp"

#include "bake/triangle_geometry.hpp"
#include "texgraph/error.hpp"

#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

namespace texgraph::lightmap {

void EmbreeDevice::onError(void* log, RTCError code, const char* message) {
    auto* errors = static_cast<ErrorLog*>(log);
    const std::lock_guard lock(errors->mutex);
    if (errors->message.empty())
        errors->message = std::string(message ? message : "unknown error") + " (code " +
                          std::to_string(static_cast<int>(code)) + ")";
}

EmbreeDevice::EmbreeDevice() : errors_(std::make_unique<ErrorLog>()) {
    device_ = rtcNewDevice(nullptr);
    if (!device_)
        throw Error("Embree: cannot create a device (error code " +
                    std::to_string(static_cast<int>(rtcGetDeviceError(nullptr))) + ")");
    rtcSetDeviceErrorFunction(device_, &EmbreeDevice::onError, errors_.get());
}

EmbreeDevice::EmbreeDevice(EmbreeDevice&& other) noexcept
    : errors_(std::move(other.errors_)), device_(std::exchange(other.device_, nullptr)) {}

EmbreeDevice& EmbreeDevice::operator=(EmbreeDevice&& other) noexcept {
    if (this != &other) {
        if (device_) rtcReleaseDevice(device_);
        device_ = std::exchange(other.device_, nullptr);
        errors_ = std::move(other.errors_);
    }
    return *this;
}

EmbreeDevice::~EmbreeDevice() {
    if (device_) rtcReleaseDevice(device_);
}

void EmbreeDevice::check(const std::string& what) const {
    std::string message;
    {
        const std::lock_guard lock(errors_->mutex);
        message = std::exchange(errors_->message, std::string());
    }
    if (!message.empty()) throw Error("Embree: " + what + ": " + message);
}

EmbreeScene::EmbreeScene(const EmbreeDevice& device, const Scene& scene) {
    scene_ = rtcNewScene(device.get());
    device.check("cannot create a scene");
    // Robust traversal: shadow rays start a hair off the surface and must not slip through shared edges.
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
    glm::dvec3 lo(std::numeric_limits<double>::max()), hi(std::numeric_limits<double>::lowest());
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
        const SceneMesh& mesh = scene.meshes[m];
        std::vector<std::uint32_t> triangles;
        for (std::uint32_t t = 0; t < triangleCount(mesh.geometry); ++t)
            if (triangleGeometry(mesh.geometry, t).valid) triangles.push_back(t);
        if (triangles.empty()) continue;
        RTCGeometry geometry = rtcNewGeometry(device.get(), RTC_GEOMETRY_TYPE_TRIANGLE);
        device.check("cannot create a triangle geometry for " + mesh.name);
        auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0,
                                                                     RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                                     mesh.geometry.vertices.size()));
        auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
            geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), triangles.size()));
        if (!vertices || !indices) {
            rtcReleaseGeometry(geometry);
            device.check("cannot allocate buffers for " + mesh.name);
            throw Error("Embree: cannot allocate buffers for " + mesh.name);
        }
        for (std::size_t v = 0; v < mesh.geometry.vertices.size(); ++v) {
            const glm::vec3& p = mesh.geometry.vertices[v].position;
            vertices[3 * v] = p.x;
            vertices[3 * v + 1] = p.y;
            vertices[3 * v + 2] = p.z;
        }
        for (std::size_t i = 0; i < triangles.size(); ++i)
            for (int corner = 0; corner < 3; ++corner) {
                const std::uint32_t index = mesh.geometry.indices[3 * triangles[i] + corner];
                indices[3 * i + corner] = index;
                lo = glm::min(lo, glm::dvec3(mesh.geometry.vertices[index].position));
                hi = glm::max(hi, glm::dvec3(mesh.geometry.vertices[index].position));
            }
        rtcCommitGeometry(geometry);
        const unsigned id = rtcAttachGeometry(scene_, geometry);
        if (geometryMesh_.size() <= id) {
            geometryMesh_.resize(id + 1, -1);
            geometryTriangles_.resize(id + 1);
        }
        geometryMesh_[id] = static_cast<int>(m);
        geometryTriangles_[id] = std::move(triangles);
        rtcReleaseGeometry(geometry); // the scene holds it now
        device.check("cannot add " + mesh.name);
    }
    rtcCommitScene(scene_);
    device.check("cannot build the scene");
    diagonal_ = hi.x >= lo.x ? glm::length(hi - lo) : 0.0;
}

EmbreeScene::EmbreeScene(EmbreeScene&& other) noexcept
    : scene_(std::exchange(other.scene_, nullptr)), diagonal_(other.diagonal_),
      geometryMesh_(std::move(other.geometryMesh_)), geometryTriangles_(std::move(other.geometryTriangles_)) {
}

EmbreeScene& EmbreeScene::operator=(EmbreeScene&& other) noexcept {
    if (this != &other) {
        if (scene_) rtcReleaseScene(scene_);
        scene_ = std::exchange(other.scene_, nullptr);
        diagonal_ = other.diagonal_;
        geometryMesh_ = std::move(other.geometryMesh_);
        geometryTriangles_ = std::move(other.geometryTriangles_);
    }
    return *this;
}

EmbreeScene::~EmbreeScene() {
    if (scene_) rtcReleaseScene(scene_);
}

bool EmbreeScene::occluded(const glm::dvec3& origin, const glm::dvec3& direction, double tFar) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay ray{};
    ray.org_x = static_cast<float>(origin.x);
    ray.org_y = static_cast<float>(origin.y);
    ray.org_z = static_cast<float>(origin.z);
    ray.dir_x = static_cast<float>(direction.x);
    ray.dir_y = static_cast<float>(direction.y);
    ray.dir_z = static_cast<float>(direction.z);
    ray.tnear = 0.0f;
    ray.tfar = static_cast<float>(std::min(tFar, static_cast<double>(std::numeric_limits<float>::max())));
    ray.mask = 0xffffffffu;
    rtcOccluded1(scene_, &context, &ray);
    return ray.tfar < 0.0f; // Embree sets tfar to -inf on a hit
}

EmbreeScene::Hit EmbreeScene::intersect(const glm::dvec3& origin, const glm::dvec3& direction,
                                        double tFar) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit query{};
    query.ray.org_x = static_cast<float>(origin.x);
    query.ray.org_y = static_cast<float>(origin.y);
    query.ray.org_z = static_cast<float>(origin.z);
    query.ray.dir_x = static_cast<float>(direction.x);
    query.ray.dir_y = static_cast<float>(direction.y);
    query.ray.dir_z = static_cast<float>(direction.z);
    query.ray.tnear = 0.0f;
    query.ray.tfar =
        static_cast<float>(std::min(tFar, static_cast<double>(std::numeric_limits<float>::max())));
    query.ray.mask = 0xffffffffu;
    query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    query.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene_, &context, &query);
    Hit hit;
    if (query.hit.geomID == RTC_INVALID_GEOMETRY_ID || query.hit.geomID >= geometryMesh_.size()) return hit;
    const auto& triangles = geometryTriangles_[query.hit.geomID];
    if (query.hit.primID >= triangles.size()) return hit;
    hit.mesh = geometryMesh_[query.hit.geomID];
    hit.triangle = triangles[query.hit.primID];
    hit.distance = query.ray.tfar;
    return hit;
}

} // namespace texgraph::lightmap
