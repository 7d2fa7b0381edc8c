// SkinnedMotion: the files round trip, frames are reproduced exactly, both interpolations
// between frames (screw, cubicScrew) are exact for a constant-rate rotation, the cubic's
// velocity is continuous at the frames and its error third order in the frame interval, and
// the chain composition of animateBoundary's transforms equals the analytic pose. A subset of
// the points (a processor mesh's) is placed exactly where the whole motion places them; a
// label or a rest point that does not match is an error.
#include "animateBoundary.hpp"
#include "skinnedMotion.hpp"
#include "testHelpers.hpp"

#include <gtest/gtest.h>

#include <iostream>
#include <numbers>

namespace aqua
{
namespace
{

constexpr double pi = std::numbers::pi;

Skeleton straightArm()
{
    Skeleton s;
    s.thoraxOrigin = {0, 1.45, 0};
    s.shoulder = {0, 1.40, 0.18};
    s.elbow = {0, 1.10, 0.18};
    s.wrist = {0, 0.85, 0.18};
    s.handEnd = {0, 0.66, 0.18};
    return s;
}

// Elevation of the whole arm about the shoulder by a(t) about z, and elbow flexion by b(t)
// about the forearm's z through the elbow, as poses M_s = D_s M_s,rest; by default a = 0.8 t,
// b = 1.2 t.
SegmentKinematics chainMotion
(
    const Skeleton& sk, int nFrames, double dt,
    double (*a)(double) = [](double t) { return 0.8 * t; },
    double (*b)(double) = [](double t) { return 1.2 * t; }
)
{
    const std::array<Pose, nSegments> rest = restPoses(sk);
    SegmentKinematics K;
    K.time.resize(static_cast<std::size_t>(nFrames));
    for (SegmentMotion& m : K.segments) m.resize(K.time.size());
    for (int k = 0; k < nFrames; ++k)
    {
        const double t = k * dt;
        K.time[static_cast<std::size_t>(k)] = t;
        const Matrix3d A = axisAngle(Vector3d::UnitZ(), a(t)), B = axisAngle(Vector3d::UnitZ(), b(t));
        const Pose D1 = makePose(A, sk.shoulder - A * sk.shoulder);
        const Pose D2 = D1 * makePose(B, sk.elbow - B * sk.elbow);
        K.segments[0].M[static_cast<std::size_t>(k)] = rest[0];
        K.segments[1].M[static_cast<std::size_t>(k)] = D1 * rest[1];
        K.segments[2].M[static_cast<std::size_t>(k)] = D2 * rest[2];
        K.segments[3].M[static_cast<std::size_t>(k)] = D2 * rest[3];
    }
    return K;
}

TEST(SkinnedMotion, ChainCompositionEqualsTheAnalyticPose)
{
    const Skeleton sk = straightArm();
    const MotionFrames F = motionFrames(chainMotion(sk, 11, 0.1), sk);
    // One point rigid on each segment.
    const Vector3d S = sk.shoulder, E = sk.elbow;
    const std::vector<Vector> rest{{0.05, 1.5, 0.0}, {0.03, 1.25, 0.2}, {0.02, 0.95, 0.17}, {0.01, 0.7, 0.19}};
    SkinWeights W;
    W.influences = F.influences;
    W.body = {1, 1, 1, 1};
    W.w.assign(4 * 5, 0.0);
    for (std::size_t i = 0; i < 4; ++i) W.w[5 * i + 1 + i] = 1;
    const SkinnedMotion motion(rest, W, F);
    std::vector<Vector> p(4);
    // At the frames exactly; between them ScLERP of the composite is second-order close.
    for (const double t : {0.0, 0.3, 0.55, 1.0})
    {
        const double tol = t == 0.55 ? 1e-3 : 1e-12;
        motion.placePoints(t, p);
        const Matrix3d A = axisAngle(Vector3d::UnitZ(), 0.8 * t), AB = A * axisAngle(Vector3d::UnitZ(), 1.2 * t);
        for (std::size_t i = 0; i < 4; ++i)
        {
            const Vector3d x(rest[i].x, rest[i].y, rest[i].z);
            Vector3d expected = x;
            if (i == 1) expected = S + A * (x - S);
            if (i >= 2) expected = S + A * (E - S) + AB * (x - E);
            EXPECT_LT((Vector3d(p[i].x, p[i].y, p[i].z) - expected).norm(), tol) << "segment " << i << " t " << t;
        }
    }
}

TEST(SkinnedMotion, FilesRoundTripAndFramesAreExact)
{
    test::TempDir dir;
    const Skeleton sk = straightArm();
    MotionFrames F = motionFrames(chainMotion(sk, 6, 0.2), sk);
    F.source = "test";
    writeMotionFrames(dir / "motion", F);
    const MotionFrames R = readMotionFrames(dir / "motion");
    ASSERT_EQ(R.times.size(), F.times.size());
    for (std::size_t k = 0; k < F.times.size(); ++k)
    {
        EXPECT_DOUBLE_EQ(R.times[k], F.times[k]);
        for (std::size_t j = 0; j < F.influences.size(); ++j)
        {
            EXPECT_LT((toPose(R.T[k][j]) - toPose(F.T[k][j])).norm(), 1e-14);
        }
    }
    EXPECT_EQ(R.skinBlending, BlendMethod::dualQuaternion);
    EXPECT_EQ(R.volumeBlending, BlendMethod::screw);
    EXPECT_EQ(R.interpolation, FrameInterpolation::cubicScrew);

    SkinWeights W;
    W.influences = F.influences;
    W.body = {0, 0};
    W.w = {0.5, 0, 0.5, 0, 0, 0, 0, 0.3, 0.7, 0};
    const std::vector<Vector> rest{{0.2, 1.2, 0.2}, {0.1, 1.0, 0.3}};
    const SkinnedMotion motion(rest, W, R);
    EXPECT_DOUBLE_EQ(motion.startTime(), 0);
    EXPECT_DOUBLE_EQ(motion.endTime(), 1.0);
    std::vector<Vector> a(2), b(2);
    for (std::size_t k = 0; k < motion.nFrames(); ++k)
    {
        motion.placePoints(motion.frameTimes()[k], a);
        motion.placePointsAtFrame(k, b);
        for (std::size_t i = 0; i < 2; ++i) EXPECT_LT(mag(a[i] - b[i]), 1e-13);
    }
    // Between frames the upper arm turns at the constant rate 0.8 rad/s about the shoulder.
    const DualQuaternion T = motion.transform(2, 0.33);
    const Matrix3d A = axisAngle(Vector3d::UnitZ(), 0.8 * 0.33);
    EXPECT_LT((toPose(T) - makePose(A, sk.shoulder - A * sk.shoulder)).norm(), 1e-13);
    // Outside the frames the ends are held.
    motion.placePoints(-1, a);
    motion.placePointsAtFrame(0, b);
    EXPECT_LT(mag(a[0] - b[0]), 1e-15);
}

// An accelerating chain: the hand's point of ChainCompositionEqualsTheAnalyticPose, placed by
// each interpolation of frames dt apart, against the analytic motion.
double elevation(double t) { return 0.8 * t + 1.5 * t * t; }
double flexion(double t) { return 1.2 * t - std::sin(2 * t); }

Vector3d analyticHand(const Skeleton& sk, const Vector3d& x, double t)
{
    const Matrix3d A = axisAngle(Vector3d::UnitZ(), elevation(t)), AB = A * axisAngle(Vector3d::UnitZ(), flexion(t));
    return sk.shoulder + A * (sk.elbow - sk.shoulder) + AB * (x - sk.elbow);
}

SkinnedMotion handPoint(const Skeleton& sk, double dt, FrameInterpolation interpolation)
{
    const MotionFrames F = motionFrames(chainMotion(sk, static_cast<int>(std::lround(1 / dt)) + 1, dt, elevation, flexion), sk);
    SkinWeights W;
    W.influences = F.influences;
    W.body = {1};
    W.w = {0, 0, 0, 0, 1};
    return SkinnedMotion({{0.01, 0.7, 0.19}}, W, F.times, F.T, BlendMethod::dualQuaternion, BlendMethod::screw, interpolation);
}

TEST(SkinnedMotion, CubicScrewIsContinuousInVelocityAndThirdOrderBetweenFrames)
{
    const Skeleton sk = straightArm();
    const Vector3d x(0.01, 0.7, 0.19);
    // The velocity on either side of the frame at t = 0.5 (one-sided differences over 1e-6 s):
    // ScLERP jumps by the acceleration times the frame interval, the cubic does not.
    const auto velocityJump = [&](const SkinnedMotion& m)
    {
        const double t = 0.5, e = 1e-6;
        std::vector<Vector> p(1), q(1);
        m.placePoints(t, p);
        m.placePoints(t - e, q);
        const Vector before = (p[0] - q[0]) / e;
        m.placePoints(t + e, q);
        const Vector after = (q[0] - p[0]) / e;
        return mag(after - before);
    };
    // The largest error of the point's position over each interval's middle and quarter points,
    // but for the first and last intervals (the cubic's velocity there is one-sided)
    const auto worstError = [&](const SkinnedMotion& m)
    {
        double worst = 0;
        std::vector<Vector> p(1);
        const std::vector<double>& tk = m.frameTimes();
        for (std::size_t k = 1; k + 2 < tk.size(); ++k)
        {
            for (const double u : {0.25, 0.5, 0.75})
            {
                const double t = tk[k] + u * (tk[k + 1] - tk[k]);
                m.placePoints(t, p);
                worst = std::max(worst, (Vector3d(p[0].x, p[0].y, p[0].z) - analyticHand(sk, x, t)).norm());
            }
        }
        return worst;
    };
    const SkinnedMotion screw = handPoint(sk, 0.05, FrameInterpolation::screw);
    const SkinnedMotion cubic = handPoint(sk, 0.05, FrameInterpolation::cubicScrew);
    // Both go through the frames.
    std::vector<Vector> p(1);
    for (const SkinnedMotion* m : {&screw, &cubic})
    {
        for (std::size_t k = 0; k < m->nFrames(); ++k)
        {
            m->placePoints(m->frameTimes()[k], p);
            EXPECT_LT((Vector3d(p[0].x, p[0].y, p[0].z) - analyticHand(sk, x, m->frameTimes()[k])).norm(), 1e-12);
        }
    }
    // ScLERP's jump is about the hand's acceleration (3-4 m/s^2) times the interval
    const double jumpScrew = velocityJump(screw), jumpCubic = velocityJump(cubic);
    EXPECT_GT(jumpScrew, 0.1) << "ScLERP's velocity jump at a frame (m/s)";
    EXPECT_LT(jumpCubic, 1e-4 * jumpScrew) << "the cubic's velocity at a frame, left against right (m/s)";
    std::cout << "velocity jump at a frame: screw " << jumpScrew << " m/s, cubicScrew " << jumpCubic << " m/s\n";
    // Halving the frame interval: ScLERP's error falls by about 4 (second order), the cubic's by
    // about 8 (third order), and the cubic is the more accurate.
    const SkinnedMotion screwHalf = handPoint(sk, 0.025, FrameInterpolation::screw);
    const SkinnedMotion cubicHalf = handPoint(sk, 0.025, FrameInterpolation::cubicScrew);
    const double eScrew = worstError(screw), eScrewHalf = worstError(screwHalf);
    const double eCubic = worstError(cubic), eCubicHalf = worstError(cubicHalf);
    EXPECT_NEAR(eScrew / eScrewHalf, 4, 0.6) << eScrew << ' ' << eScrewHalf;
    EXPECT_NEAR(eCubic / eCubicHalf, 8, 1.5) << eCubic << ' ' << eCubicHalf;
    EXPECT_LT(eCubic, 0.5 * eScrew);
    std::cout << "largest error, dt 0.05 and 0.025 s: screw " << eScrew << ", " << eScrewHalf << " m; cubicScrew " << eCubic
              << ", " << eCubicHalf << " m\n";
}

TEST(SkinnedMotion, SubsetPlacesItsPointsAsTheWholeMotion)
{
    const Skeleton sk = straightArm();
    const MotionFrames F = motionFrames(chainMotion(sk, 11, 0.1), sk);
    // Five points with different blends of the world and the four segments; one on the body
    const std::vector<Vector> rest{{0.05, 1.5, 0.0}, {0.03, 1.25, 0.2}, {0.02, 0.95, 0.17}, {0.01, 0.7, 0.19}, {0.1, 1.1, 0.1}};
    SkinWeights W;
    W.influences = F.influences;
    W.body = {0, 1, 0, 0, 0};
    W.w = {1, 0, 0, 0, 0,   0, 0.2, 0.8, 0, 0,   0.1, 0, 0.4, 0.5, 0,   0, 0, 0, 0.3, 0.7,   0.5, 0.5, 0, 0, 0};
    const SkinnedMotion motion(rest, W, F);
    const std::vector<label> points{4, 1, 3};
    const std::vector<Vector> meshPoints{rest[4], rest[1], rest[3]};
    const SkinnedMotion part = motion.subset(points, meshPoints);
    ASSERT_EQ(part.nPoints(), 3u);
    EXPECT_EQ(part.weights().body, (std::vector<char>{0, 1, 0}));
    std::vector<Vector> all(5), some(3);
    double worst = 0, moved = 0;
    for (const double t : {0.0, 0.25, 0.55, 1.0})
    {
        motion.placePoints(t, all);
        part.placePoints(t, some);
        for (std::size_t i = 0; i < points.size(); ++i)
        {
            worst = std::max(worst, mag(some[i] - all[std::size_t(points[i])]));
            moved = std::max(moved, mag(some[i] - rest[std::size_t(points[i])]));
        }
    }
    EXPECT_EQ(worst, 0.0);      // bit for bit: the processes of a parallel run agree
    EXPECT_GT(moved, 0.01);

    EXPECT_THROW(motion.subset(std::vector<label>{5}), FatalError);
    std::vector<Vector> shifted = meshPoints;
    shifted[2].x += 1e-6;
    try
    {
        motion.subset(points, shifted);
        FAIL();
    }
    catch (const FatalError& e)
    {
        EXPECT_NE(std::string(e.what()).find("the mesh changed after the case was decomposed"), std::string::npos) << e.what();
    }
}

TEST(SkinnedMotion, ReadErrorsNameTheFile)
{
    test::TempDir dir;
    const Skeleton sk = straightArm();
    writeMotionFrames(dir / "motion", motionFrames(chainMotion(sk, 3, 0.1), sk));
    {
        std::ofstream os(dir / "motion/motionProperties", std::ios::app);
        os << "skinBlending dqsx;\n";
    }
    try
    {
        readMotionFrames(dir / "motion");
        FAIL();
    }
    catch (const FatalIOError& e)
    {
        EXPECT_NE(std::string(e.what()).find("dqsx"), std::string::npos);
        EXPECT_EQ(e.validChoices(), blendMethodNames());
    }
}

} // namespace
} // namespace aqua
