// Unit dual quaternions: exact rotations at any angle (180 degrees included), rigid motions,
// logarithm and exponential, screw interpolation.
#include "dualQuaternion.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

namespace aqua
{
namespace
{

constexpr double pi = std::numbers::pi;

Matrix3d randomRotation(std::mt19937& g, double angle)
{
    std::normal_distribution<double> n;
    return axisAngle(Vector3d(n(g), n(g), n(g)).normalized(), angle);
}

TEST(DualQuaternion, MatrixToQuaternionRoundTripAtAllAngles)
{
    std::mt19937 g(3);
    for (const double angle : {0.0, 1e-9, 0.3, pi / 2, 2.0, pi - 1e-7, pi})
    {
        for (int k = 0; k < 20; ++k)
        {
            const Matrix3d R = randomRotation(g, angle);
            const Quaternion q = quaternionFromMatrix(R);
            EXPECT_NEAR(dot(q, q), 1, 1e-15);
            EXPECT_GE(q.w, 0);
            EXPECT_LT((rotationMatrix(q) - R).norm(), 1e-14) << "angle " << angle;
        }
    }
}

TEST(DualQuaternion, ExactAt180DegreesAboutEachAxis)
{
    for (int a = 0; a < 3; ++a)
    {
        const Matrix3d R = axisAngle(Vector3d::Unit(a), pi);
        const Quaternion q = quaternionFromMatrix(R);
        EXPECT_NEAR(q.w, 0, 1e-16);
        EXPECT_NEAR(std::abs(a == 0 ? q.x : a == 1 ? q.y : q.z), 1, 1e-16);
        EXPECT_LT((rotationMatrix(q) - R).norm(), 1e-15);
    }
}

TEST(DualQuaternion, RigidMotionOfPointsAndComposition)
{
    std::mt19937 g(5);
    const Matrix3d R1 = randomRotation(g, 2.5), R2 = randomRotation(g, pi);
    const Vector3d t1(0.3, -1, 2), t2(-0.2, 0.5, 0.1);
    const DualQuaternion a = dualQuaternion(R1, t1), b = dualQuaternion(R2, t2);
    const Vector x{0.4, -0.7, 1.3};
    const Vector3d xe(x.x, x.y, x.z);
    const Vector y = transformPoint(a, x);
    const Vector3d ye = R1 * xe + t1;
    EXPECT_NEAR(y.x, ye.x(), 1e-14);
    EXPECT_NEAR(y.y, ye.y(), 1e-14);
    EXPECT_NEAR(y.z, ye.z(), 1e-14);
    EXPECT_LT((translation(a) - t1).norm(), 1e-14);
    const Pose ab = toPose(a * b);
    const Pose expected = makePose(R1, t1) * makePose(R2, t2);
    EXPECT_LT((ab - expected).norm(), 1e-14);
    EXPECT_LT((toPose(a * inverse(a)) - Pose::Identity()).norm(), 1e-15);
}

TEST(DualQuaternion, LogAndExpAreInverses)
{
    std::mt19937 g(7);
    for (const double angle : {0.0, 1e-6, 0.7, 3.0, pi})
    {
        const DualQuaternion q = dualQuaternion(randomRotation(g, angle), Vector3d(0.1, 0.2, -0.3));
        const Twist xi = logTwist(q);
        EXPECT_NEAR(xi.omega.norm(), angle, 1e-12);
        EXPECT_LT((toPose(expTwist(xi)) - toPose(q)).norm(), 1e-13) << "angle " << angle;
        const Vector x{1, 2, 3};
        const Vector a = applyTwist(xi, x), b = transformPoint(q, x);
        EXPECT_LT(mag(a - b), 1e-13);
    }
}

TEST(DualQuaternion, ScrewOfARotationAboutAnOffsetAxis)
{
    // A rotation about the z axis through c: the twist's v = -omega x c, and sclerp turns at a
    // constant rate about that same axis.
    const Vector3d c(1, 2, 0);
    const double theta = 2.0;
    const Matrix3d R = axisAngle(Vector3d::UnitZ(), theta);
    const DualQuaternion q = dualQuaternion(R, c - R * c);
    const Twist xi = logTwist(q);
    EXPECT_LT((xi.v + xi.omega.cross(c)).norm(), 1e-14);
    const DualQuaternion half = sclerp(DualQuaternion::identity(), q, 0.25);
    const Matrix3d Rq = axisAngle(Vector3d::UnitZ(), theta / 4);
    EXPECT_LT((toPose(half) - makePose(Rq, c - Rq * c)).norm(), 1e-14);
}

} // namespace
} // namespace aqua
