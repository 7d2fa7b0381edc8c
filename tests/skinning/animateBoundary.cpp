// animateBoundary's mesh check: a moderate rotation of the arm in the box keeps every cell
// valid; a motion that folds the mesh stops with the frame, time, cell and location.
#include "animateBoundary.hpp"
#include "computeSkinWeights.hpp"
#include "dictionaryIO.hpp"
#include "skinningTestMeshes.hpp"
#include "testHelpers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <sstream>

namespace aqua
{
namespace
{

struct ArmCase
{
    PolyMesh mesh;
    Skeleton sk;
    SkinWeights W;
    explicit ArmCase(const std::string& skinWeightsDict = "volumeWeights { method harmonic; }", int n = 2,
                     double halfWidth = 0.1, double side = 0.6, double length = 1.2)
    :
        mesh(test::armBoxMesh(n, halfWidth, side, length)),
        sk(test::armSkeleton(side))
    {
        std::ostringstream log;
        W = computeSkinWeights(mesh, sk, readSkinWeightSettings(parseDictionary(skinWeightsDict, "d"), mesh), log);
    }
};

struct RotationLimit
{
    double angle = 0;           // rad: the largest rotation tried with every cell valid
    double minVolume = 0;       // m^3: the smallest cell volume up to it
    double maxNonOrth = 0;      // deg: the largest non-orthogonality up to it
    Vector firstInverted;       // m: the rest centre of the first inverted cell
};

// The arm turned by step, 2 step, ... up to maxAngle (rad) about the shoulder; stops at the
// first angle with a non-positive cell volume (animateBoundary's check, frameQuality()).
RotationLimit rotationLimit(const ArmCase& c, double step, double maxAngle)
{
    PolyMesh mesh = c.mesh;
    const MeshGeometry g0 = mesh.geometry();
    const std::vector<double> rest = g0.cellVolumes;
    RotationLimit r;
    r.minVolume = *std::min_element(rest.begin(), rest.end());
    std::vector<Vector> points(mesh.points.size());
    for (int k = 1; k * step <= maxAngle + 1e-12; ++k)
    {
        const SkinnedMotion motion(c.mesh.points, c.W, motionFrames(test::armRotation(c.sk, k * step, 2), c.sk));
        motion.placePointsAtFrame(1, points);
        const FrameQuality q = frameQuality(mesh, points, rest);
        if (!(q.minVolume > 0))
        {
            r.firstInverted = g0.cellCentres[static_cast<std::size_t>(q.minVolumeCell)];
            break;
        }
        r.angle = k * step;
        r.minVolume = std::min(r.minVolume, q.minVolume);
        r.maxNonOrth = std::max(r.maxNonOrth, q.maxNonOrth);
    }
    return r;
}

TEST(AnimateBoundary, ModerateRotationKeepsEveryCell)
{
    ArmCase c;
    // 0.08 rad: the hand (0.56 m from the shoulder) moves 0.045 m towards the box side 0.2 m
    // away; the harmonic weight falls steeply next to the bar, so much more folds this tight box
    // (the inversion limit of architecture.md section 6).
    const SkinnedMotion motion(c.mesh.points, c.W, motionFrames(test::armRotation(c.sk, 0.08, 5), c.sk));
    test::TempDir dir;
    std::ostringstream log;
    const auto rows = checkMotionQuality(c.mesh, motion, AnimateBoundarySettings{}, dir.path(), log);
    ASSERT_EQ(rows.size(), 5u);
    EXPECT_NEAR(rows[0].maxVolumeRatio, 1, 1e-9);
    EXPECT_GT(rows[4].maxVolumeRatio, 1.2);
    for (const FrameQuality& r : rows) EXPECT_GT(r.minVolume, 0);
    EXPECT_TRUE(std::filesystem::exists(dir / "quality.dat"));
    // The preview: a series and one file per time.
    std::vector<label> body;
    for (const std::string& name : c.W.bodyPatches) body.push_back(c.mesh.findPatch(name));
    writeBodyPreview(c.mesh, body, motion, 2, dir / "preview", log);
    EXPECT_TRUE(std::filesystem::exists(dir / "preview/body.vtk.series"));
    EXPECT_TRUE(std::filesystem::exists(dir / "preview/body_2.vtk"));
    EXPECT_FALSE(std::filesystem::exists(dir / "preview/body_3.vtk"));
}

TEST(AnimateBoundary, InvertedCellStopsWithFrameTimeCellAndLocation)
{
    ArmCase c;
    // The arm turned by 170 degrees inside a box 0.2 m wider than it: the cells between arm and
    // box side fold.
    const SkinnedMotion motion(c.mesh.points, c.W, motionFrames(test::armRotation(c.sk, 2.97, 4), c.sk));
    test::TempDir dir;
    std::ostringstream log;
    try
    {
        checkMotionQuality(c.mesh, motion, AnimateBoundarySettings{}, dir.path(), log);
        FAIL() << "no inverted cell found";
    }
    catch (const FatalError& e)
    {
        const std::string m = e.what();
        EXPECT_NE(m.find("Inverted cell: at frame"), std::string::npos) << m;
        EXPECT_NE(m.find("time"), std::string::npos);
        EXPECT_NE(m.find(" at ("), std::string::npos);
    }
    EXPECT_TRUE(std::filesystem::exists(dir / "quality.dat"));
}

TEST(AnimateBoundary, DistanceRatioWeightsTurnTheArmMuchFurtherThanHarmonic)
{
    // A thin arm (0.1 m square) in a box 1.0 x 1.0 m across and 1.6 m long (0.45 m from the
    // hand to the box sides, 0.6 m beyond its end): harmonic weights fall steeply next to the
    // hand and fold its cells after a few degrees; the distance ratio spreads the fall-off over
    // the distance to the box.
    const ArmCase harmonic("volumeWeights { method harmonic; }", 2, 0.05, 1.0, 1.6);
    const ArmCase distanceRatio("volumeWeights { method distanceRatio; }", 2, 0.05, 1.0, 1.6);
    const double step = 0.02;
    const RotationLimit h = rotationLimit(harmonic, step, 3.0);
    const RotationLimit d = rotationLimit(distanceRatio, step, 3.0);
    std::cout << "arm in a box, largest rotation with every cell valid: harmonic " << h.angle << " rad (min volume "
              << h.minVolume << " m^3, max non-orthogonality " << h.maxNonOrth << " deg), distanceRatio " << d.angle
              << " rad (min volume " << d.minVolume << " m^3, max non-orthogonality " << d.maxNonOrth << " deg); first inverted "
              << "cells at (" << h.firstInverted.x << " " << h.firstInverted.y << " " << h.firstInverted.z << "), ("
              << d.firstInverted.x << " " << d.firstInverted.y << " " << d.firstInverted.z << ") m\n";
    EXPECT_GE(h.angle, 0.08);           // ModerateRotationKeepsEveryCell
    EXPECT_LT(h.angle, 3.0);            // it does fold before 3 rad
    EXPECT_GT(d.angle, 3 * h.angle);     // measured: 0.16 and 0.74 rad
    EXPECT_GT(d.minVolume, 0);
}

TEST(AnimateBoundary, SettingsErrors)
{
    auto reason = [](const std::string& text)
    {
        try
        {
            readAnimateBoundarySettings(parseDictionary(text, "system/animateBoundaryDict"));
        }
        catch (const FatalIOError& e)
        {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(reason("skinBlending dqsx;").find("linear dualQuaternion screw"), std::string::npos);
    EXPECT_NE(reason("checkEvery 0;").find("out of range"), std::string::npos);
    EXPECT_NE(reason("preview { rte 3; }").find("Unknown keyword"), std::string::npos);
    EXPECT_NE(reason("checkTimes (0 1 2);").find("pairs of times"), std::string::npos);
    EXPECT_NE(reason("checkTimes (0 1 0.5 2);").find("must not decrease"), std::string::npos);
    const AnimateBoundarySettings s = readAnimateBoundarySettings(parseDictionary("volumeBlending linear;", "d"));
    EXPECT_EQ(s.volumeBlending, BlendMethod::linear);
    EXPECT_EQ(s.skinBlending, BlendMethod::dualQuaternion);
}

TEST(AnimateBoundary, CheckTimesSelectTheFramesOfTheirWindows)
{
    // Frames every 0.1 s from 0 to 2 s; windows [0.2, 0.5] and [1.5, 1.8], every second frame
    // of them and the last.
    std::vector<double> times;
    for (int k = 0; k <= 20; ++k) times.push_back(0.1 * k);
    AnimateBoundarySettings s = readAnimateBoundarySettings(parseDictionary("checkTimes (0.2 0.5 1.5 1.8); checkEvery 2;", "d"));
    EXPECT_EQ(framesToCheck(times, s), (std::vector<std::size_t>{2, 4, 15, 17, 18}));
    s.checkTimes.clear();
    s.checkEvery = 7;
    EXPECT_EQ(framesToCheck(times, s), (std::vector<std::size_t>{0, 7, 14, 20}));
    s.checkTimes = {2.5, 3};
    EXPECT_THROW(framesToCheck(times, s), FatalError);

    // The motion that folds the mesh at its last frames passes when only the first are checked.
    ArmCase c;
    const SkinnedMotion motion(c.mesh.points, c.W, motionFrames(test::armRotation(c.sk, 2.97, 4), c.sk));
    AnimateBoundarySettings first;
    first.checkTimes = {motion.frameTimes()[0], motion.frameTimes()[0]};
    test::TempDir dir;
    std::ostringstream log;
    const auto rows = checkMotionQuality(c.mesh, motion, first, dir.path(), log);
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_GT(rows[0].minVolume, 0);
    // The preview of the same windows: of 0, 1/3, 2/3 and 1 s only the times in [0, 0.5] s.
    std::vector<label> body;
    for (const std::string& name : c.W.bodyPatches) body.push_back(c.mesh.findPatch(name));
    writeBodyPreview(c.mesh, body, motion, 3, dir / "preview", log, {0, 0.5});
    EXPECT_TRUE(std::filesystem::exists(dir / "preview/body_1.vtk"));
    EXPECT_FALSE(std::filesystem::exists(dir / "preview/body_2.vtk"));
    EXPECT_NE(test::readText(dir / "preview/body.vtk.series").find("\"time\" : 0.333"), std::string::npos);
}

} // namespace
} // namespace aqua
