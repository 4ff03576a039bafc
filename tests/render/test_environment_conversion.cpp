// Every environment representation converted into every other by the device's conversion pass, against the
// CPU conversion (convertEnvironment, the same formulas in double precision) and against the closed-form
// environment, and converted back (round trips), at two resolutions.
#include "gpu_test.hpp"
#include "texgraph/environment_sources.hpp"
#include "texgraph/error.hpp"
#include "texgraph/gpu/gpu_environment.hpp"
#include "texgraph/gpu/sampler_cache.hpp"

#include <gtest/gtest.h>
#include <iostream>

namespace texgraph::testing {
namespace {

glm::dvec3 environment(const glm::dvec3& direction) {
    return glm::clamp(proceduralEnvironment(direction), 0.0, 1.0);
}

std::string nameOf(EnvironmentMapKind kind) {
    return std::string(environmentMapKindName(kind));
}

class EnvironmentConversionTest : public GpuTest {
protected:
    EnvironmentImages convertOnDevice(EnvironmentConverter& converter, const EnvironmentImages& from,
                                      EnvironmentMapKind to, int size) {
        const EnvironmentTextures source(context(), from);
        const GpuEnvironment destination(context(), to, size, TargetFormat::Rgba32F);
        converter.convert(source.view(), destination);
        return destination.readback(context());
    }
};

TEST_F(EnvironmentConversionTest, EveryKindBecomesEveryOtherAsOnTheCpu) {
    EnvironmentConverter converter(context(), shaders(), engine().samplers());
    for (const EnvironmentMapKind from : kEnvironmentMapKinds) {
        const EnvironmentImages source = makeEnvironmentImages(from, 64, environment);
        for (const EnvironmentMapKind to : kEnvironmentMapKinds) {
            if (to == from) continue;
            const EnvironmentImages gpu = convertOnDevice(converter, source, to, 64);
            const EnvironmentImages cpu = convertEnvironment(source, to, 64);
            const EnvironmentImages exact = makeEnvironmentImages(to, 64, environment);
            const EnvironmentDifference agreement = compareEnvironments(gpu, cpu);
            const EnvironmentDifference error = compareEnvironments(gpu, exact);
            std::cout << nameOf(from) << " -> " << nameOf(to) << " at 64: against the CPU RMS "
                      << agreement.rms * 255 << "/255 (max " << agreement.max * 255
                      << "), against the exact map RMS " << error.rms * 255 << "/255\n";
            // The two differ where the device filters across cube faces (seamless) and the CPU lookup
            // clamps to each face, and by the device's 8-bit filter weights: a small fraction of texels.
            EXPECT_LT(agreement.rms, 1.5 / 255) << nameOf(from) << " -> " << nameOf(to);
            // The environment's one-degree lines and sun edge are finer than a texel at 64 (1.4 degrees on a
            // cube face's centre): measured 7.3 to 18.4/255 RMS, the most from the sphere map, whose back
            // hemisphere is squeezed into its rim.
            EXPECT_LT(error.rms, 22.0 / 255) << nameOf(from) << " -> " << nameOf(to);
            for (const Image& layer : gpu.layers)
                for (const float value : layer.pixels)
                    ASSERT_TRUE(std::isfinite(value));
        }
    }
}

TEST_F(EnvironmentConversionTest, RoundTripsComeBackCloserAtHigherResolution) {
    EnvironmentConverter converter(context(), shaders(), engine().samplers());
    for (const EnvironmentMapKind from : kEnvironmentMapKinds)
        for (const EnvironmentMapKind via : kEnvironmentMapKinds) {
            if (via == from) continue;
            double previous = 1e9;
            for (const int size : {32, 128}) {
                const EnvironmentImages source = makeEnvironmentImages(from, size, environment);
                // Through the other representation at twice the size, so that the way there loses little.
                const EnvironmentImages there = convertOnDevice(converter, source, via, 2 * size);
                const EnvironmentImages back = convertOnDevice(converter, there, from, size);
                const EnvironmentDifference trip = compareEnvironments(back, source);
                std::cout << nameOf(from) << " -> " << nameOf(via) << " -> " << nameOf(from) << " at " << size
                          << ": RMS " << trip.rms * 255 << "/255, max " << trip.max * 255 << "/255\n";
                EXPECT_LT(trip.rms, previous) << "finer maps lose less on the way";
                previous = trip.rms;
            }
            // Measured 4.9 to 8.8/255 at 128: two box filters of the one-degree lines.
            EXPECT_LT(previous, 10.0 / 255) << nameOf(from) << " via " << nameOf(via) << " at 128";
        }
}

TEST_F(EnvironmentConversionTest, BadBlendsAreRefused) {
    EnvironmentConverter converter(context(), shaders(), engine().samplers());
    const EnvironmentTextures cube(context(),
                                   makeEnvironmentImages(EnvironmentMapKind::Cube, 8, environment));
    const EnvironmentTextures sphere(context(),
                                     makeEnvironmentImages(EnvironmentMapKind::Sphere, 8, environment));
    const GpuEnvironment destination(context(), EnvironmentMapKind::LatLong, 8);
    const EnvironmentBlend mixedKinds{
        .sources = {cube.view(), sphere.view()}, .weights = {0.5f, 0.5f}, .warp = {}};
    EXPECT_THROW(converter.blend(mixedKinds, destination), Error);
    EXPECT_THROW(converter.blend(EnvironmentBlend{}, destination), Error);
    EXPECT_THROW(converter.convert(cube.view(), destination, 0), Error);
    EXPECT_THROW(GpuEnvironment(context(), EnvironmentMapKind::Cube, 0), Error);
}

} // namespace
} // namespace texgraph::testing
