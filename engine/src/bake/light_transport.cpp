// Monte Carlo light transport over Embree: next-event estimation for the bake (punctual lights and an
// emitter sample at every vertex, the sky where paths escape), plain cosine-sampled paths for the
// reference. Every surface is Lambertian and one-sided.
#include "bake/light_transport.hpp"

#include "bake/triangle_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/constants.hpp>
#include <limits>

namespace texgraph::lightmap {

LightTransport::LightTransport(const EmbreeScene& rays, const Scene& scene, const LightSet& lights)
    : rays_(rays), scene_(scene), lights_(lights), skySampler_(lights.sky),
      // 1e-4 of the scene's size is hundreds of float steps at its coordinates, and far below a texel.
      rayOffset_(1e-4 * std::max(rays.diagonal(), 1e-3)) {
    faceNormals_.resize(scene.meshes.size());
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
        const SceneMesh& mesh = scene.meshes[m];
        const bool emits = luminance(mesh.emission) > 0.0;
        for (std::uint32_t t = 0; t < triangleCount(mesh.geometry); ++t) {
            const TriangleGeometry g = triangleGeometry(mesh.geometry, t);
            faceNormals_[m].push_back(g.valid ? g.normal : glm::dvec3(0.0));
            if (!emits || !g.valid) continue;
            emitters_.push_back({static_cast<int>(m), {g.p[0], g.p[1], g.p[2]}, g.normal, g.area});
            emittedPower_ += luminance(mesh.emission) * g.area;
            emitterCdf_.push_back(emittedPower_);
        }
    }
    for (double& c : emitterCdf_)
        c /= emittedPower_;
}

bool LightTransport::indirectMatters(int bounces) const {
    if (hasSky() || !emitters_.empty()) return true;
    if (bounces <= 0 || lights_.lights.empty()) return false;
    return std::any_of(scene_.meshes.begin(), scene_.meshes.end(),
                       [](const SceneMesh& mesh) { return luminance(mesh.albedo) > 0.0; });
}

glm::dvec3 LightTransport::punctual(const SurfacePoint& point, RayCounts& counts) const {
    const glm::dvec3 origin = point.position + rayOffset_ * point.geometricNormal;
    glm::dvec3 total(0.0);
    for (const Light& light : lights_.lights) {
        const LightSample toLight = sampleLight(light, point.position, rayOffset_);
        if (toLight.normalIrradiance == glm::dvec3(0.0)) continue;
        // Light-map surfaces are one-sided: a light behind the face lights nothing, whatever the
        // interpolated normal says.
        if (glm::dot(point.geometricNormal, toLight.towardsLight) <= 0.0) continue;
        const double cosine = glm::dot(point.normal, toLight.towardsLight);
        if (cosine <= 0.0) continue;
        ++counts.shadow;
        const double tFar =
            std::isinf(toLight.distance) ? toLight.distance : toLight.distance - 2.0 * rayOffset_;
        if (tFar > 0.0 && rays_.occluded(origin, toLight.towardsLight, tFar)) continue;
        total += toLight.normalIrradiance * cosine;
    }
    return total;
}

glm::dvec3 LightTransport::emitterSample(const SurfacePoint& point, SplitMix& random,
                                         RayCounts& counts) const {
    if (emitters_.empty()) return glm::dvec3(0.0);
    const double pick = random.uniform();
    const std::size_t index = std::min<std::size_t>(
        static_cast<std::size_t>(std::upper_bound(emitterCdf_.begin(), emitterCdf_.end(), pick) -
                                 emitterCdf_.begin()),
        emitters_.size() - 1);
    const Emitter& emitter = emitters_[index];
    const SceneMesh& mesh = scene_.meshes[static_cast<std::size_t>(emitter.mesh)];
    const double u1 = random.uniform(), u2 = random.uniform();
    const glm::dvec3 target =
        pointOnTriangle(emitter.corners[0], emitter.corners[1], emitter.corners[2], u1, u2);
    const glm::dvec3 offset = target - point.position;
    const double distanceSquared = glm::dot(offset, offset);
    if (!(distanceSquared > rayOffset_ * rayOffset_)) return glm::dvec3(0.0);
    const double distance = std::sqrt(distanceSquared);
    const glm::dvec3 towards = offset / distance;
    const double cosReceiver = glm::dot(point.normal, towards);
    const double cosEmitter = -glm::dot(emitter.normal, towards); // emitters light from their front face only
    if (glm::dot(point.geometricNormal, towards) <= 0.0 || cosReceiver <= 0.0 || cosEmitter <= 0.0)
        return glm::dvec3(0.0);
    ++counts.path;
    const glm::dvec3 origin = point.position + rayOffset_ * point.geometricNormal;
    // The shadow ray runs from the lifted origin to the point itself, ending short of the emitter's
    // plane: along the point's own direction, the lift would reach the plane first at grazing angles (at
    // 16 degrees, 3.6 lifts early), and the emitter would shadow itself.
    const glm::dvec3 segment = target - origin;
    const double length = glm::length(segment);
    if (rays_.occluded(origin, segment / length, length - rayOffset_)) return glm::dvec3(0.0);
    const double lightDensity = emitterDensity(mesh, distance, cosEmitter);
    const double cosineDensity = cosReceiver * glm::one_over_pi<double>();
    // E = ∫ L cos θ dω, one sample at the light's density, weighted by the balance heuristic.
    return mesh.emission * (cosReceiver / (lightDensity + cosineDensity));
}

double LightTransport::emitterDensity(const SceneMesh& mesh, double distance, double cosEmitter) const {
    // A triangle is picked with chance luminance × area / power and a point on it with density 1 / area,
    // so the area density is luminance / power whatever the triangle; d² / cos turns it into solid angle.
    return luminance(mesh.emission) / emittedPower_ * (distance * distance / cosEmitter);
}

glm::dvec3 LightTransport::sky(const glm::dvec3& direction) const {
    return hasSky() ? lights_.sky.radiance(direction) * lights_.sky.intensity : glm::dvec3(0.0);
}

glm::dvec3 LightTransport::skySample(const SurfacePoint& point, SplitMix& random, RayCounts& counts) const {
    if (skySampler_.empty()) return glm::dvec3(0.0);
    const double u1 = random.uniform(), u2 = random.uniform(), u3 = random.uniform(), u4 = random.uniform();
    const SkySampler::Sample drawn = skySampler_.sample(u1, u2, u3, u4);
    const double cosReceiver = glm::dot(point.normal, drawn.direction);
    if (glm::dot(point.geometricNormal, drawn.direction) <= 0.0 || cosReceiver <= 0.0 ||
        !(drawn.density > 0.0))
        return glm::dvec3(0.0);
    ++counts.path;
    const glm::dvec3 origin = point.position + rayOffset_ * point.geometricNormal;
    if (rays_.occluded(origin, drawn.direction, std::numeric_limits<double>::infinity()))
        return glm::dvec3(0.0);
    return sky(drawn.direction) * (cosReceiver / (drawn.density + cosReceiver * glm::one_over_pi<double>()));
}

bool LightTransport::hitPoint(const EmbreeScene::Hit& hit, const glm::dvec3& origin,
                              const glm::dvec3& direction, SurfacePoint& point) const {
    const glm::dvec3& normal = faceNormals_[static_cast<std::size_t>(hit.mesh)][hit.triangle];
    if (glm::dot(normal, direction) >= 0.0) return false; // the back of a one-sided surface
    point.position = origin + hit.distance * direction;
    point.normal = normal;
    point.geometricNormal = normal;
    return true;
}

glm::dvec3 LightTransport::pathRadiance(const glm::dvec3& origin, const glm::dvec3& direction,
                                        double cosineDensity, int bouncesLeft, SplitMix& random,
                                        RayCounts& counts) const {
    ++counts.path;
    const EmbreeScene::Hit hit = rays_.intersect(origin, direction, std::numeric_limits<double>::infinity());
    if (hit.mesh < 0)
        return skySampler_.empty()
                   ? sky(direction)
                   : sky(direction) * (cosineDensity / (cosineDensity + skySampler_.density(direction)));
    SurfacePoint point;
    if (!hitPoint(hit, origin, direction, point)) return glm::dvec3(0.0);
    const SceneMesh& mesh = scene_.meshes[static_cast<std::size_t>(hit.mesh)];
    glm::dvec3 radiance(0.0);
    if (luminance(mesh.emission) > 0.0) {
        const double lightDensity = emitterDensity(mesh, hit.distance, -glm::dot(point.normal, direction));
        radiance += mesh.emission * (cosineDensity / (cosineDensity + lightDensity));
    }
    if (bouncesLeft <= 0 || mesh.albedo == glm::dvec3(0.0)) return radiance;
    const glm::dvec3 lit =
        punctual(point, counts) + emitterSample(point, random, counts) + skySample(point, random, counts);
    const double u1 = random.uniform(), u2 = random.uniform();
    const glm::dvec3 next = cosineDirection(point.normal, u1, u2);
    const glm::dvec3 further = pathRadiance(point.position + rayOffset_ * point.geometricNormal, next,
                                            glm::dot(next, point.normal) * glm::one_over_pi<double>(),
                                            bouncesLeft - 1, random, counts);
    return radiance + mesh.albedo * (lit * glm::one_over_pi<double>() + further);
}

glm::dvec3 LightTransport::referenceRadiance(const glm::dvec3& origin, const glm::dvec3& direction,
                                             int bouncesLeft, SplitMix& random, RayCounts& counts) const {
    ++counts.path;
    const EmbreeScene::Hit hit = rays_.intersect(origin, direction, std::numeric_limits<double>::infinity());
    if (hit.mesh < 0) return sky(direction);
    SurfacePoint point;
    if (!hitPoint(hit, origin, direction, point)) return glm::dvec3(0.0);
    const SceneMesh& mesh = scene_.meshes[static_cast<std::size_t>(hit.mesh)];
    glm::dvec3 radiance = mesh.emission;
    if (bouncesLeft <= 0 || mesh.albedo == glm::dvec3(0.0)) return radiance;
    const double u1 = random.uniform(), u2 = random.uniform();
    const glm::dvec3 next = cosineDirection(point.normal, u1, u2);
    const glm::dvec3 further = referenceRadiance(point.position + rayOffset_ * point.geometricNormal, next,
                                                 bouncesLeft - 1, random, counts);
    return radiance + mesh.albedo * (punctual(point, counts) * glm::one_over_pi<double>() + further);
}

} // namespace texgraph::lightmap
