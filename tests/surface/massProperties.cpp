// Volumes and centres of closed surfaces, whole and cut by planes, against closed-form answers.
#include "bodySegments.hpp"
#include "massProperties.hpp"
#include "shapes.hpp"

#include <gtest/gtest.h>

#include <numbers>

using namespace aqua;
using aqua::test::cylinder;
using aqua::test::sphere;

namespace
{
constexpr double pi = std::numbers::pi;
}

TEST(MassProperties, polygonalCylinderExactly)
{
    const TriSurface s = cylinder(0.1, 0.2, 1.2, 12, 3);
    const VolumeIntegrals v = volumeIntegrals(s);
    EXPECT_NEAR(v.volume, test::polygonalCylinderVolume(0.1, 1.0, 12), 1e-14);
    EXPECT_NEAR(v.centre().y, 0.7, 1e-13);
    EXPECT_NEAR(v.centre().x, 0, 1e-13);
}

TEST(MassProperties, cylinderAndSphereWithinHalfAPercent)
{
    const VolumeIntegrals c = volumeIntegrals(cylinder(0.05, 0, 0.4, 128));
    EXPECT_NEAR(c.volume / (pi * 0.05 * 0.05 * 0.4), 1, 0.005);
    const VolumeIntegrals s = volumeIntegrals(sphere(0.12, {1, 2, 3}, 128, 64));
    EXPECT_NEAR(s.volume / (4.0 / 3.0 * pi * std::pow(0.12, 3)), 1, 0.005);
    EXPECT_NEAR(s.centre().x, 1, 1e-9);
    EXPECT_NEAR(s.centre().y, 2, 1e-9);
    EXPECT_NEAR(s.centre().z, 3, 1e-9);
}

TEST(MassProperties, sphericalCapCutByAPlane)
{
    // Cap of height h of a sphere of radius R: V = pi h^2 (3R - h) / 3, centroid at
    // 3 (2R - h)^2 / (4 (3R - h)) from the centre.
    const double R = 0.1, h = 0.04;
    const TriSurface s = sphere(R, {0, 0, 0}, 200, 100);
    const Vector n = Vector{1, 2, 2} / 3.0;
    const VolumeIntegrals cap = clippedVolumeIntegrals(s, Plane{(R - h) * n, n});
    EXPECT_NEAR(cap.volume / (pi * h * h * (3 * R - h) / 3), 1, 0.005);
    const double zBar = 3 * std::pow(2 * R - h, 2) / (4 * (3 * R - h));
    EXPECT_NEAR(dot(cap.centre(), n) / zBar, 1, 0.005);
    EXPECT_NEAR(mag(cap.centre() - dot(cap.centre(), n) * n), 0, 1e-4);
}

TEST(MassProperties, clippedPolygonalCylinderExactly)
{
    // A plane across the axis: the kept part is a shorter prism, exact up to round-off,
    // also when the plane cuts through the middle of triangles.
    const TriSurface s = cylinder(0.1, 0, 1, 16, 1);
    const VolumeIntegrals part = clippedVolumeIntegrals(s, Plane{{0, 0.37, 0}, {0, 1, 0}});
    EXPECT_NEAR(part.volume, test::polygonalCylinderVolume(0.1, 0.63, 16), 1e-14);
    EXPECT_NEAR(part.centre().y, 0.37 + 0.63 / 2, 1e-13);
}

TEST(BodySegments, cylinderInFourSegments)
{
    // A "limb" along -Y: joints at y = 0.75, 0.5, 0.25, hand tip at 0; each segment a
    // quarter of the cylinder.
    const double R = 0.05;
    const TriSurface s = cylinder(R, 0, 1, 128, 8);
    Skeleton sk;
    sk.thoraxOrigin = Vector3d(0, 1, 0);
    sk.shoulder = Vector3d(0, 0.75, 0);
    sk.elbow = Vector3d(0, 0.5, 0);
    sk.wrist = Vector3d(0, 0.25, 0);
    sk.handEnd = Vector3d(0, 0, 0);
    const BodySegments seg(s, segmentChain(sk));
    const double quarter = pi * R * R * 0.25;
    double sum = 0;
    for (int k = 0; k < 4; ++k)
    {
        const VolumeIntegrals& v = seg.segments()[std::size_t(k)];
        EXPECT_NEAR(v.volume / quarter, 1, 0.005) << "segment " << k;
        EXPECT_NEAR(v.centre().y, 0.875 - 0.25 * k, 1e-9) << "segment " << k;
        sum += v.volume;
    }
    EXPECT_NEAR(sum, seg.body().volume, 1e-12 * seg.body().volume);
    EXPECT_EQ(seg.segmentOf({R, 0.9, 0}), 0);
    EXPECT_EQ(seg.segmentOf({0, 0.6, R}), 1);
    EXPECT_EQ(seg.segmentOf({-R, 0.3, 0}), 2);
    EXPECT_EQ(seg.segmentOf({0, 0.1, -R}), 3);
}

TEST(BodySegments, aPlaneCuttingTheTrunkTooLeavesItProximal)
{
    // A plane that cuts the body elsewhere too: a second cylinder beside the limb, which the
    // shoulder's plane also crosses, stays proximal (with the thorax origin in it). The limb
    // points up from the shoulder (a raised arm: the plane bisects it and the direction from IJ).
    TriSurface s = cylinder(0.05, 0, 1, 64, 8);
    TriSurface other = cylinder(0.05, 0, 1, 64, 8);
    for (Vector& p : other.points) p.x += 0.5;
    const label offset = label(s.points.size());
    s.points.insert(s.points.end(), other.points.begin(), other.points.end());
    for (auto t : other.triangles) s.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
    Skeleton sk;
    sk.thoraxOrigin = Vector3d(0.5, 0.5, 0);       // in the other cylinder, which the plane at y = 0.25 cuts too
    sk.shoulder = Vector3d(0, 0.25, 0);
    sk.elbow = Vector3d(0, 0.5, 0);
    sk.wrist = Vector3d(0, 0.75, 0);
    sk.handEnd = Vector3d(0, 1, 0);
    const BodySegments seg(s, segmentChain(sk));
    const double cyl = volumeIntegrals(cylinder(0.05, 0, 1, 64, 8)).volume;
    EXPECT_NEAR(seg.segments()[0].volume / (cyl * 1.25), 1, 1e-9);
    EXPECT_NEAR(seg.segments()[3].volume / (cyl * 0.25), 1, 1e-9);
    EXPECT_EQ(seg.segmentOf({0.55, 0.9, 0}), 0);
}
