// Blending: a single bone is its rigid transform, the candy wrapper (LBS collapses, dual
// quaternions keep the volume), screw blending turns a point by exactly w theta.
#include "blend.hpp"
#include "skinningTestMeshes.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace aqua
{
namespace
{

constexpr double pi = std::numbers::pi;

TEST(Blend, SingleBoneReproducesItsRigidTransform)
{
    const DualQuaternion T0 = dualQuaternion(axisAngle(Vector3d(1, 2, 3).normalized(), 2.9), Vector3d(0.5, -0.2, 1.1));
    const DualQuaternion T1 = dualQuaternion(axisAngle(Vector3d(0, 1, 0), pi), Vector3d(-1, 0, 2));
    BlendTransforms B;
    const std::array<DualQuaternion, 3> T{DualQuaternion::identity(), T0, T1};
    B.set(T);
    const std::array<double, 3> w0{0, 1, 0}, w1{0, 0, 1};
    for (const BlendMethod m : {BlendMethod::linear, BlendMethod::dualQuaternion, BlendMethod::screw})
    {
        for (const Vector& x : {Vector{0.3, 0.4, -2}, Vector{10, -3, 7}})
        {
            EXPECT_LT(mag(blendPoint(m, B, w0, x) - transformPoint(T0, x)), 1e-12) << blendMethodName(m);
            EXPECT_LT(mag(blendPoint(m, B, w1, x) - transformPoint(T1, x)), 1e-12) << blendMethodName(m);
        }
    }
}

TEST(Blend, ScrewBlendingTurnsByTheWeightTimesTheAngle)
{
    const Vector3d c(0.2, 0.1, 0);
    const double theta = pi;
    const Matrix3d R = axisAngle(Vector3d::UnitZ(), theta);
    BlendTransforms B;
    const std::array<DualQuaternion, 2> T{DualQuaternion::identity(), dualQuaternion(R, c - R * c)};
    B.set(T);
    const Vector x{1.2, 0.1, 0.5};      // 1 m from the axis, along +x
    for (const double w : {0.1, 0.25, 0.5, 0.9})
    {
        const std::array<double, 2> wt{1 - w, w};
        const Vector y = blendPoint(BlendMethod::screw, B, wt, x);
        EXPECT_NEAR(std::atan2(y.y - c.y(), y.x - c.x()), w * theta, 1e-12);
        EXPECT_NEAR(y.z, 0.5, 1e-14);
        // dual quaternions: 2 atan2(w sin(theta/2), 1 - w + w cos(theta/2)) (architecture.md)
        const Vector d = blendPoint(BlendMethod::dualQuaternion, B, wt, x);
        EXPECT_NEAR(std::atan2(d.y - c.y(), d.x - c.x()), 2 * std::atan2(w * std::sin(theta / 2), 1 - w + w * std::cos(theta / 2)), 1e-12);
    }
}

// Candy wrapper: a cylinder (radius 0.05 m, x from -0.2 to 0.2) with its right half twisted by
// 180 degrees about its axis; weights ramp linearly from the left bone to the right one over
// |x| < 0.05.
TEST(Blend, CandyWrapper)
{
    const test::Surface s = test::cylinderSurface(48, 40, 0.05, -0.2, 0.2);
    const double v0 = test::enclosedVolume(s.points, s.tris);
    EXPECT_NEAR(v0, pi * 0.05 * 0.05 * 0.4, 0.01 * v0);
    BlendTransforms B;
    const std::array<DualQuaternion, 2> T{DualQuaternion::identity(), dualQuaternion(axisAngle(Vector3d::UnitX(), pi), Vector3d::Zero())};
    B.set(T);
    auto deformed = [&](BlendMethod m)
    {
        std::vector<Vector> p(s.points.size());
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            const double w = std::clamp((s.points[i].x + 0.05) / 0.1, 0.0, 1.0);
            const std::array<double, 2> wt{1 - w, w};
            p[i] = blendPoint(m, B, wt, s.points[i]);
        }
        return p;
    };
    // The ring at the joint (x = 0: ring 20 of 40): its radius after blending.
    auto jointRadius = [&](const std::vector<Vector>& p)
    {
        double r = 0;
        for (int k = 0; k < 48; ++k) r = std::max(r, std::hypot(p[20 * 48 + k].y, p[20 * 48 + k].z));
        return r;
    };
    const auto lbs = deformed(BlendMethod::linear);
    const double lbsArea = pi * std::pow(jointRadius(lbs), 2), area0 = pi * 0.05 * 0.05;
    EXPECT_LT(lbsArea, 0.5 * area0) << "linear blending keeps " << lbsArea / area0 << " of the cross-section";
    EXPECT_LT(test::enclosedVolume(lbs, s.tris), 0.9 * v0);
    for (const BlendMethod m : {BlendMethod::dualQuaternion, BlendMethod::screw})
    {
        const auto p = deformed(m);
        EXPECT_NEAR(test::enclosedVolume(p, s.tris), v0, 0.05 * v0) << blendMethodName(m);
        EXPECT_NEAR(jointRadius(p), 0.05, 1e-12) << blendMethodName(m);
    }
}

TEST(Blend, UnknownMethodNamesTheChoices)
{
    try
    {
        blendMethod("dqsx", {"system/animateBoundaryDict", 17, 17}, "skinBlending");
        FAIL() << "no error";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.where().firstLine, 17);
        EXPECT_EQ(e.validChoices(), blendMethodNames());
    }
}

} // namespace
} // namespace aqua
