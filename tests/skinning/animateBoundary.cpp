// animateBoundary's mesh check: a moderate rotation of the arm in the box keeps every cell
// valid; a motion that folds the mesh stops with the frame, time, cell and location.
#include "animateBoundary.hpp"
#include "computeSkinWeights.hpp"
#include "dictionaryIO.hpp"
#include "skinningTestMeshes.hpp"
#include "testHelpers.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace aqua
{
namespace
{

// The arm (x from 0.4 to 1.0) turned about the shoulder by up to `angle` (rad) about y.
SegmentKinematics armRotation(const Skeleton& sk, double angle, int nFrames)
{
    const std::array<Pose, nSegments> rest = restPoses(sk);
    SegmentKinematics K;
    K.time.resize(static_cast<std::size_t>(nFrames));
    for (SegmentMotion& m : K.segments) m.resize(K.time.size());
    for (int k = 0; k < nFrames; ++k)
    {
        const double u = static_cast<double>(k) / (nFrames - 1);
        K.time[static_cast<std::size_t>(k)] = u;
        const Matrix3d A = axisAngle(Vector3d::UnitY(), angle * u);
        const Pose D = makePose(A, sk.shoulder - A * sk.shoulder);
        K.segments[0].M[static_cast<std::size_t>(k)] = rest[0];
        for (std::size_t s = 1; s < nSegments; ++s) K.segments[s].M[static_cast<std::size_t>(k)] = D * rest[s];
    }
    return K;
}

struct ArmCase
{
    PolyMesh mesh = test::armBoxMesh(2);
    Skeleton sk = test::armSkeleton();
    SkinWeights W;
    ArmCase()
    {
        std::ostringstream log;
        W = computeSkinWeights(mesh, sk, readSkinWeightSettings(Dictionary("d"), mesh), log);
    }
};

TEST(AnimateBoundary, ModerateRotationKeepsEveryCell)
{
    ArmCase c;
    // 0.08 rad: the hand (0.56 m from the shoulder) moves 0.045 m towards the box side 0.2 m
    // away; the harmonic weight falls steeply next to the bar, so much more folds this tight box
    // (the inversion limit of architecture.md section 6).
    const SkinnedMotion motion(c.mesh.points, c.W, motionFrames(armRotation(c.sk, 0.08, 5), c.sk));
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
    const SkinnedMotion motion(c.mesh.points, c.W, motionFrames(armRotation(c.sk, 2.97, 4), c.sk));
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
    const AnimateBoundarySettings s = readAnimateBoundarySettings(parseDictionary("volumeBlending linear;", "d"));
    EXPECT_EQ(s.volumeBlending, BlendMethod::linear);
    EXPECT_EQ(s.skinBlending, BlendMethod::dualQuaternion);
}

} // namespace
} // namespace aqua
