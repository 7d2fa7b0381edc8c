// Tests of readKinematicsTables: the tables of writeKinematicsTables read back to round-off,
// interpolation between frames (exact for cubic origins, close to the analytic scaption between
// frames, frames returned unchanged), and bad tables refused naming the file, line and column.
#include "readKinematicsTables.hpp"
#include "scaptionMotion.hpp"
#include "testHelpers.hpp"
#include "writeKinematicsTables.hpp"

#include "dictionaryIO.hpp"
#include "error.hpp"

#include <gtest/gtest.h>

#include <numbers>

using namespace aqua;
using namespace aqua::test;
namespace fs = std::filesystem;

namespace
{

SegmentKinematics scaption(double rate)
{
    ScaptionParameters p;
    p.minElevation = 0.1;
    p.maxElevation = 2.0;
    p.period = 2;
    p.planeAngle = 35 * std::numbers::pi / 180;
    return ScaptionMotion(defaultSkeleton(), p).sample(rate, 2.0);
}

std::string expectIOError(const fs::path& dir)
{
    try
    {
        readKinematicsTables(dir);
    }
    catch (const FatalIOError& e)
    {
        return e.what();
    }
    ADD_FAILURE() << "no FatalIOError";
    return {};
}

//- Replace the first occurrence of `from` in a file.
void edit(const fs::path& file, const std::string& from, const std::string& to)
{
    std::string text = readFileContents(file);
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    writeText(file, text);
}

} // namespace

TEST(readKinematicsTables, roundTrip)
{
    TempDir dir;
    const SegmentKinematics K = scaption(50);
    writeKinematicsTables(dir / "kinematics", K, "test scaption");
    const SegmentKinematics R = readKinematicsTables(dir / "kinematics");
    ASSERT_EQ(R.nFrames(), K.nFrames());
    for (std::size_t i = 0; i < K.nFrames(); ++i)
    {
        EXPECT_NEAR(R.time[i], K.time[i], 1e-14);
        for (std::size_t s = 0; s < nSegments; ++s)
        {
            const SegmentMotion& a = K.segments[s];
            const SegmentMotion& b = R.segments[s];
            EXPECT_LT((a.M[i] - b.M[i]).cwiseAbs().maxCoeff(), 1e-14);
            EXPECT_LT((a.omega[i] - b.omega[i]).norm(), 1e-13);
            EXPECT_LT((a.alpha[i] - b.alpha[i]).norm(), 1e-13);
            EXPECT_LT((a.velocity[i] - b.velocity[i]).norm(), 1e-13);
            EXPECT_LT((a.acceleration[i] - b.acceleration[i]).norm(), 1e-13);
        }
    }
}

TEST(readKinematicsTables, framesReturnedUnchanged)
{
    const SegmentKinematics K = scaption(20);
    for (const std::size_t i : {std::size_t(0), std::size_t(7), K.nFrames() - 1})
    {
        const auto at = kinematicsAt(K, K.time[i]);
        for (const Segment s : allSegments)
        {
            EXPECT_EQ(at[static_cast<std::size_t>(s)].M, K[s].M[i]);
            EXPECT_EQ(at[static_cast<std::size_t>(s)].omega, K[s].omega[i]);
            EXPECT_EQ(at[static_cast<std::size_t>(s)].acceleration, K[s].acceleration[i]);
        }
    }
}

TEST(readKinematicsTables, cubicOriginAndQuadraticVelocityExact)
{
    // x(t) = (t^3, 1 - 2 t^2, 0.5 t), v = x', a = x'' (a linear: exact too); R = Rot(Z, 0) fixed
    SegmentKinematics K;
    K.time = {0.0, 0.3, 0.7, 1.0};
    for (SegmentMotion& m : K.segments) m.resize(K.nFrames());
    auto x = [](double t) { return Vector3d(t * t * t, 1 - 2 * t * t, 0.5 * t); };
    auto v = [](double t) { return Vector3d(3 * t * t, -4 * t, 0.5); };
    auto a = [](double t) { return Vector3d(6 * t, -4, 0); };
    for (SegmentMotion& m : K.segments)
    {
        for (std::size_t i = 0; i < K.nFrames(); ++i)
        {
            m.M[i] = makePose(Matrix3d::Identity(), x(K.time[i]));
            m.velocity[i] = v(K.time[i]);
            m.acceleration[i] = a(K.time[i]);
        }
    }
    for (const double t : {0.05, 0.31, 0.5, 0.99})
    {
        const SegmentState s = kinematicsAt(K, t)[1];
        EXPECT_LT((s.M.topRightCorner<3, 1>() - x(t)).norm(), 1e-14) << t;
        EXPECT_LT((s.velocity - v(t)).norm(), 1e-14) << t;
        EXPECT_LT((s.acceleration - a(t)).norm(), 1e-14) << t;
        EXPECT_LT((s.M.topLeftCorner<3, 3>() - Matrix3d::Identity()).norm(), 1e-15);
    }
    EXPECT_THROW(kinematicsAt(K, 1.01), FatalError);
    EXPECT_THROW(kinematicsAt(K, -0.01), FatalError);
}

TEST(readKinematicsTables, interpolatesScaptionBetweenFrames)
{
    ScaptionParameters p;
    p.minElevation = 0.1;
    p.maxElevation = 2.0;
    p.period = 2;
    p.planeAngle = 35 * std::numbers::pi / 180;
    const ScaptionMotion motion(defaultSkeleton(), p);
    const SegmentKinematics K = motion.sample(50, 2.0);
    double maxRotation = 0, maxOrigin = 0, maxOrtho = 0;
    for (double t = 0.013; t < 0.98; t += 0.037)        // inside the rising half (no reversal)
    {
        const auto at = kinematicsAt(K, t);
        const auto exact = motion.poses(t);
        for (std::size_t s = 0; s < nSegments; ++s)
        {
            const Matrix3d R = at[s].M.topLeftCorner<3, 3>();
            maxRotation = std::max(maxRotation, (R - exact[s].topLeftCorner<3, 3>()).norm());
            maxOrigin = std::max(maxOrigin, (at[s].M.topRightCorner<3, 1>() - exact[s].topRightCorner<3, 1>()).norm());
            maxOrtho = std::max(maxOrtho, (R.transpose() * R - Matrix3d::Identity()).norm());
            EXPECT_NEAR(at[s].M.row(3).norm(), 1.0, 1e-15);
        }
    }
    // h = 0.02 s, omega = 1.9 rad/s: the Hermite error is about (omega h)^4 / 384 ~ 5e-9
    EXPECT_LT(maxRotation, 1e-7);
    EXPECT_LT(maxOrigin, 1e-7);
    EXPECT_LT(maxOrtho, 1e-14);
    EXPECT_GT(maxRotation, 0.0);    // the frames were not simply copied
}

TEST(readKinematicsTables, nearestRotation)
{
    const Matrix3d Q = axisAngle(Vector3d(1, 2, 3).normalized(), 0.7);
    Matrix3d A = 1.3 * Q;
    A(0, 1) += 1e-3;
    const Matrix3d R = nearestRotation(A);
    EXPECT_LT((R.transpose() * R - Matrix3d::Identity()).norm(), 1e-14);
    EXPECT_NEAR(R.determinant(), 1, 1e-14);
    EXPECT_LT((R - Q).norm(), 1e-3);
    EXPECT_LT((nearestRotation(Q) - Q).norm(), 1e-15);
}

TEST(readKinematicsTables, badTables)
{
    TempDir dir;
    const fs::path k = dir / "kinematics";
    auto fresh = [&] { writeKinematicsTables(k, scaption(10), "test"); };

    fresh();
    fs::remove(k / "linearAccelerations.dat");
    std::string m = expectIOError(k);
    EXPECT_NE(m.find("linearAccelerations.dat"), std::string::npos) << m;

    // a short row: line 6 is the second data row (4 '#' lines, then rows)
    fresh();
    {
        std::string text = readFileContents(k / "angularVelocities.dat");
        const std::size_t row2 = text.find('\n', text.find("\n0.1\t") + 1);
        ASSERT_NE(row2, std::string::npos);
        const std::size_t lastTab = text.rfind('\t', row2);
        text.erase(lastTab, row2 - lastTab);
        writeText(k / "angularVelocities.dat", text);
    }
    m = expectIOError(k);
    EXPECT_NE(m.find("angularVelocities.dat at line 6"), std::string::npos) << m;
    EXPECT_NE(m.find("expected 13"), std::string::npos) << m;

    fresh();
    edit(k / "poses.dat", "\n0.1\t", "\n0.1\tabc");
    m = expectIOError(k);
    EXPECT_NE(m.find("\"abc"), std::string::npos) << m;
    EXPECT_NE(m.find("column 2 (thorax.R11 [-])"), std::string::npos) << m;
    EXPECT_NE(m.find("poses.dat at line 6"), std::string::npos) << m;

    fresh();
    edit(k / "linearVelocities.dat", "upperArm.vY [m/s]", "upperArm.vy [m/s]");
    m = expectIOError(k);
    EXPECT_NE(m.find("column 6"), std::string::npos) << m;
    EXPECT_NE(m.find("upperArm.vY [m/s]"), std::string::npos) << m;

    fresh();
    edit(k / "angularAccelerations.dat", "\n0.2\t", "\n0.05\t");
    m = expectIOError(k);
    EXPECT_NE(m.find("times must increase"), std::string::npos) << m;
    EXPECT_NE(m.find("angularAccelerations.dat at line 7"), std::string::npos) << m;

    fresh();
    edit(k / "linearVelocities.dat", "\n0.2\t", "\n0.25\t");
    m = expectIOError(k);
    EXPECT_NE(m.find("differs from poses.dat"), std::string::npos) << m;

    fresh();
    edit(k / "poses.dat", "\n0.1\t1\t", "\n0.1\t2\t");
    m = expectIOError(k);
    EXPECT_NE(m.find("not a rotation"), std::string::npos) << m;
}
