// The analytic sculling: periodic, the elbow draws a figure of eight (its path crosses itself
// at t = 0 and T/2 with different directions), a single elevation harmonic is a rotation about
// a fixed axis; the synthetic markers of it recover the poses to 1e-9 (in memory) and through
// processKinematics -writeSyntheticC3d to the C3D file's float precision.
#include "dictionaryIO.hpp"
#include "markerKinematics.hpp"
#include "readKinematicsTables.hpp"
#include "readC3d.hpp"
#include "scullingMotion.hpp"
#include "synthesizeMarkers.hpp"
#include "syntheticC3d.hpp"
#include "testHelpers.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <numbers>
#include <sstream>

using namespace aqua;

namespace
{

constexpr double deg = std::numbers::pi / 180;

Vector3d origin(const Pose& M) { return M.topRightCorner<3, 1>(); }

TEST(scullingMotion, periodicFigureOfEight)
{
    const Skeleton sk = defaultSkeleton();
    const ScullingParameters p;
    const ScullingMotion motion(sk, p);
    const auto a = motion.poses(0.3), b = motion.poses(0.3 + p.period);
    for (std::size_t s = 0; s < nSegments; ++s) EXPECT_LT((a[s] - b[s]).norm(), 1e-12);
    // the elbow: forearm frame's origin is the wrist, so carry the rest elbow with the upper arm
    const Pose restInv = inversePose(restPoses(sk)[1]);
    auto elbow = [&](double t)
    {
        const Pose M = motion.poses(t)[1] * restInv;
        return Vector3d(M.topLeftCorner<3, 3>() * sk.elbow + M.topRightCorner<3, 1>());
    };
    EXPECT_LT((elbow(0) - elbow(p.period / 2)).norm(), 1e-12);
    const double h = 1e-5;
    const Vector3d v0 = (elbow(h) - elbow(-h)).normalized(), v1 = (elbow(p.period / 2 + h) - elbow(p.period / 2 - h)).normalized();
    EXPECT_LT(v0.dot(v1), 0.9) << "the path crosses itself at an angle";
    EXPECT_GT((elbow(p.period / 4) - elbow(3 * p.period / 4)).norm(), 0.1) << "the two lobes are apart";
    EXPECT_LT((origin(motion.poses(0.7)[0]) - sk.thoraxOrigin).norm(), 1e-15);
}

TEST(scullingMotion, singleElevationHarmonicIsAFixedAxisRotation)
{
    const Skeleton sk = defaultSkeleton();
    ScullingParameters p;
    p.period = 2;
    p.elevation = {0.5, {{1, 0.3, 0}}};
    p.planeAngle = {0, {}};
    p.axialRotation = {0, {}};
    p.elbowFlexion = {0, {}};
    const SegmentKinematics K = ScullingMotion(sk, p).sample(50, 2);
    const double w = std::numbers::pi;
    for (std::size_t i = 0; i < K.nFrames(); i += 9)
    {
        const double rate = 0.3 * w * std::cos(w * K.time[i]);
        for (std::size_t s = 1; s < nSegments; ++s)
        {
            EXPECT_LT((K.segments[s].omega[i] - rate * Vector3d::UnitZ()).norm(), 1e-6) << s << ' ' << K.time[i];
            const Vector3d r = origin(K.segments[s].M[i]) - sk.shoulder;
            EXPECT_LT((K.segments[s].velocity[i] - K.segments[s].omega[i].cross(r)).norm(), 1e-6);
        }
    }
}

TEST(scullingMotion, syntheticMarkersRoundTripTo1e9)
{
    const Skeleton sk = defaultSkeleton();
    const ScullingMotion motion(sk, ScullingParameters{});
    const Landmarks L = syntheticLandmarks(sk);
    SyntheticMarkerOptions o;
    o.duration = 1.2;
    const MarkerData markers = synthesizeMarkers([&](double t) { return motion.poses(t); }, restPoses(sk), L, o);
    KinematicsSettings s;
    s.filter = false;
    s.ghFromMarker = true;
    std::ostringstream log;
    const MarkerKinematics r = markerKinematics(markers, s, log);
    const auto rest = restPoses(sk), frames = segmentPoses(L);
    ASSERT_EQ(r.kinematics.nFrames(), 121u);
    for (std::size_t i = 0; i < r.kinematics.nFrames(); ++i)
    {
        const auto M = motion.poses(r.kinematics.time[i]);
        for (std::size_t k = 0; k < nSegments; ++k)
        {
            const Pose expected = M[k] * inversePose(rest[k]) * frames[k];
            const Pose& got = r.kinematics.segments[k].M[i];
            if (k == 1)
            {
                // The upper arm's Z uses US (METHOD.md section 1), which the elbow flexion moves
                // relative to the humerus: only its origin (GH) and Y axis ride on the upper arm.
                EXPECT_LT((got.col(1) - expected.col(1)).cwiseAbs().maxCoeff(), 1e-9) << i;
                EXPECT_LT((got.col(3) - expected.col(3)).cwiseAbs().maxCoeff(), 1e-9) << i;
                continue;
            }
            EXPECT_LT((got - expected).cwiseAbs().maxCoeff(), 1e-9) << k << ' ' << i;
        }
    }
    // the synthetic landmarks' frames are close to the skeleton's rest frames
    for (std::size_t k = 0; k < nSegments; ++k)
    {
        EXPECT_LT((origin(frames[k]) - origin(rest[k])).norm(), 0.0101) << k;
        const Matrix3d R = frames[k].topLeftCorner<3, 3>().transpose() * rest[k].topLeftCorner<3, 3>();
        EXPECT_LT(logSO3(R).norm(), 10 * deg) << k;
    }
}

TEST(scullingMotion, writeSyntheticC3dFromTheCommandLine)
{
    test::TempDir dir;
    std::filesystem::create_directories(dir / "system");
    std::ofstream(dir / "system/kinematicsDict")
        << "FoamFile { version 2.0; format ascii; class dictionary; object kinematicsDict; }\n"
           "source sculling;\nsculling { period 1.2; duration 1.2; rate 100; elevation { mean 80; harmonics (2 10 0); } }\n";
    const std::string app = std::string(AQUA_BIN_DIR) + "/processKinematics -case " + dir.path().string();
    test::CommandResult r = test::run(app + " -writeSyntheticC3d trial.c3d -noise 0.001 -gaps EL:10:5");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const C3dFile c3d = readC3d(dir / "trial.c3d");
    EXPECT_EQ(c3d.markers.nFrames(), 121);
    EXPECT_DOUBLE_EQ(c3d.markers.rate, 100);
    EXPECT_EQ(c3d.markers.labels.front(), "IJ");
    const int el = static_cast<int>(std::find(c3d.markers.labels.begin(), c3d.markers.labels.end(), "EL") - c3d.markers.labels.begin());
    EXPECT_TRUE(c3d.markers.isMissing(12, el));
    EXPECT_FALSE(c3d.markers.isMissing(15, el));
    // noise-free: a spot-checked coordinate equals the analytic marker to float precision
    r = test::run(app + " -writeSyntheticC3d clean.c3d");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const C3dFile clean = readC3d(dir / "clean.c3d");
    const ScullingMotion motion(defaultSkeleton(), ScullingParameters{1.2, {80 * deg, {{2, 10 * deg, 0}}}});
    SyntheticMarkerOptions o;
    o.duration = 1.2;
    const MarkerData expected = synthesizeMarkers([&](double t) { return motion.poses(t); }, restPoses(defaultSkeleton()),
                                                  syntheticLandmarks(defaultSkeleton()), o);
    EXPECT_LT((clean.markers.position(57, 9) - expected.position(57, 9)).norm(), 1e-6);
    EXPECT_GT((c3d.markers.position(57, 9) - expected.position(57, 9)).norm(), 1e-6) << "noise was added";
    r = test::run(app + " -writeSyntheticC3d bad.c3d -gaps XY:1:2");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.output.find("Unknown landmark \"XY\""), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "bad.c3d"));
}

TEST(scullingMotion, markersOnTheCasesLandmarksRecoverTheSkeletonsFrames)
{
    // With constant/landmarks (makeMannequin writes it with constant/skeleton, whose frames are
    // those landmarks' frames) the markers sit on them: read back without filter, the poses are
    // the analytic ones to the C3D file's float precision (mm, 7 digits), for every segment
    // (the upper arm's origin and Y; its Z follows US). Built on the skeleton alone, the frames
    // differ from the rest frames by up to 10 degrees (syntheticLandmarks()).
    test::TempDir dir;
    const std::string bin = std::string(AQUA_BIN_DIR) + "/";
    const std::string onCase = " -case " + dir.path().string();
    test::CommandResult r = test::run(bin + "makeMannequin" + onCase + " -coarse -elevation 80 -planeAngle 60 -elbowFlexion 30");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const std::string header = "FoamFile { version 2.0; format ascii; class dictionary; object kinematicsDict; }\n";
    std::filesystem::create_directories(dir / "system");
    std::ofstream(dir / "system/strokeDict")
        << header << "source sculling;\nsculling { period 1.2; duration 1.2; rate 100; elevation { mean 80; harmonics (2 10 0); }\n"
           "planeAngle { mean 60; harmonics (1 30 0); } axialRotation { mean 0; harmonics (1 20 90); }\n"
           "elbowFlexion { mean 0; harmonics (1 15 0); } }\n";
    r = test::run(bin + "processKinematics" + onCase + " -dict system/strokeDict -writeSyntheticC3d clean.c3d");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("Markers placed at the landmarks of"), std::string::npos) << r.output;
    std::ofstream(dir / "system/kinematicsDict")
        << header << "source c3d;\nfile \"clean.c3d\";\nfilter { type none; }\nglenohumeralCentre { method marker; }\n";
    r = test::run(bin + "processKinematics" + onCase);
    ASSERT_EQ(r.exitCode, 0) << r.output;

    const Skeleton sk = readSkeleton(readDictionary(dir / "constant/skeleton"));
    const ScullingMotion motion(sk, ScullingParameters{1.2, {80 * deg, {{2, 10 * deg, 0}}}, {60 * deg, {{1, 30 * deg, 0}}},
                                                       {0, {{1, 20 * deg, 90 * deg}}}, {0, {{1, 15 * deg, 0}}}});
    const SegmentKinematics K = readKinematicsTables(dir / "constant/kinematics");
    ASSERT_EQ(K.nFrames(), 121u);
    double worst = 0;
    for (std::size_t i = 0; i < K.nFrames(); ++i)
    {
        const auto M = motion.poses(K.time[i]);
        for (std::size_t k = 0; k < nSegments; ++k)
        {
            const Pose& got = K.segments[k].M[i];
            for (const int col : k == 1 ? std::vector<int>{1, 3} : std::vector<int>{0, 1, 2, 3})
            {
                worst = std::max(worst, (got.col(col) - M[k].col(col)).cwiseAbs().maxCoeff());
            }
        }
    }
    std::cout << "poses from the markers on the landmarks: within " << worst << " of the analytic ones\n";
    EXPECT_LT(worst, 1e-5);     // measured 1.1e-6
}

} // namespace
