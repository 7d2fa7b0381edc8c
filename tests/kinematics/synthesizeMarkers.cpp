// Tests of the synthetic markers: noise-free markers rebuild the analytic segment frames,
// noise has the requested standard deviation, gaps are where they were asked for.
#include "synthesizeMarkers.hpp"

#include "kinematicsTestHelpers.hpp"
#include "scaptionMotion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace aqua;
using namespace aqua::test;

namespace
{

constexpr double deg = std::numbers::pi / 180;

} // namespace

TEST(synthesizeMarkers, noiseFreeMarkersRebuildTheFrames)
{
    const Landmarks L = restLandmarks();
    const Skeleton sk{"test", L.IJ, L.GH, 0.5 * (L.EL + L.EM), 0.5 * (L.US + L.RS), L.M3, {}};
    const ScaptionMotion motion(sk, ScaptionParameters{0, 120 * deg, 2, 40 * deg});
    const auto rest = restPoses(sk);
    SyntheticMarkerOptions o;
    o.duration = 2;
    o.labelPrefix = "s:";
    const MarkerData m = synthesizeMarkers([&](double t) { return motion.poses(t); }, rest, L, o);
    ASSERT_EQ(m.nFrames(), 201);
    EXPECT_EQ(m.labels[0], "s:IJ");
    const auto restFrames = segmentPoses(L);
    for (int f = 0; f < m.nFrames(); f += 7)
    {
        const Landmarks Lt{m.position(f, 0), m.position(f, 1), m.position(f, 2), m.position(f, 3), m.position(f, 4),
                           m.position(f, 5), m.position(f, 6), m.position(f, 7), m.position(f, 8), m.position(f, 9)};
        const auto frames = segmentPoses(Lt);
        const auto M = motion.poses(f / 100.0);
        for (std::size_t s = 0; s < nSegments; ++s)
        {
            const Pose expected = M[s] * inversePose(rest[s]) * restFrames[s];
            EXPECT_NEAR((frames[s] - expected).cwiseAbs().maxCoeff(), 0, 1e-12) << s << ' ' << f;
        }
    }
}

TEST(synthesizeMarkers, noiseAndGaps)
{
    const Landmarks L = restLandmarks();
    const auto rest = segmentPoses(L);
    SyntheticMarkerOptions o;
    o.duration = 20;
    o.noise = 1e-3;
    o.gaps = {{"EL", 10, 5}, {"M3", 1990, 50}};
    const MarkerData m = synthesizeMarkers([&](double) { return rest; }, rest, L, o);
    double sum = 0, sumSq = 0;
    int n = 0;
    for (int f = 0; f < m.nFrames(); ++f)
    {
        if (m.isMissing(f, 0)) continue;
        const Vector3d e = m.position(f, 0) - L.IJ;
        for (int c = 0; c < 3; ++c, ++n) { sum += e[c]; sumSq += e[c] * e[c]; }
    }
    EXPECT_NEAR(sum / n, 0, 1e-4);
    EXPECT_NEAR(std::sqrt(sumSq / n), 1e-3, 5e-5);
    for (int f = 0; f < m.nFrames(); ++f)
    {
        EXPECT_EQ(m.isMissing(f, 5), f >= 10 && f < 15) << f;
        EXPECT_EQ(m.isMissing(f, 9), f >= 1990) << f;
    }
}
