// Embree's device and scene behind move-only owners, so that every handle is released exactly once, also
// when a bake throws. Only what the baker asks of Embree is here: occlusion along a ray segment and the
// first surface a ray hits.
#pragma once

#include "texgraph/lightmap_scene.hpp"

#include <embree3/rtcore.h>
#include <glm/glm.hpp>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace texgraph::lightmap {

class EmbreeDevice {
public:
    EmbreeDevice();
    EmbreeDevice(EmbreeDevice&& other) noexcept;
    EmbreeDevice& operator=(EmbreeDevice&& other) noexcept;
    EmbreeDevice(const EmbreeDevice&) = delete;
    EmbreeDevice& operator=(const EmbreeDevice&) = delete;
    ~EmbreeDevice();

    RTCDevice get() const { return device_; }
    // Throws texgraph::Error with Embree's message when an error was reported since the last check.
    void check(const std::string& what) const;

private:
    // Embree reports errors through a C callback; they are kept here (at a stable address) until checked.
    struct ErrorLog {
        std::mutex mutex;
        std::string message;
    };
    static void onError(void* log, RTCError code, const char* message);

    std::unique_ptr<ErrorLog> errors_;
    RTCDevice device_ = nullptr;
};

class EmbreeScene {
public:
    // Every valid triangle of every mesh (TriangleGeometry::valid), in one committed scene.
    EmbreeScene(const EmbreeDevice& device, const Scene& scene);
    EmbreeScene(EmbreeScene&& other) noexcept;
    EmbreeScene& operator=(EmbreeScene&& other) noexcept;
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;
    ~EmbreeScene();

    // Whether anything lies on the segment origin + t * direction, 0 <= t <= tFar. Thread-safe.
    bool occluded(const glm::dvec3& origin, const glm::dvec3& direction, double tFar) const;
    struct Hit {
        int mesh = -1;              // index into Scene::meshes; -1: the ray hit nothing
        std::uint32_t triangle = 0; // the mesh's triangle number (index / 3)
        double distance = 0.0;
    };
    // The first surface along origin + t * direction, 0 < t <= tFar. Thread-safe.
    Hit intersect(const glm::dvec3& origin, const glm::dvec3& direction, double tFar) const;
    // The diagonal of the scene's bounding box (0 for an empty scene).
    double diagonal() const { return diagonal_; }

private:
    RTCScene scene_ = nullptr;
    double diagonal_ = 0.0;
    // Per Embree geometry: the mesh it holds and its triangles' numbers in the mesh (degenerate ones are
    // not traced, so Embree's primitive numbers skip them).
    std::vector<int> geometryMesh_;
    std::vector<std::vector<std::uint32_t>> geometryTriangles_;
};

} // namespace texgraph::lightmap
