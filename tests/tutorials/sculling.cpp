// The sculling tutorial end to end on its tiny case (tutorials/swimming/sculling, Allrun -tiny:
// about 12,000 cells, 120 solver steps over two 1.2 s strokes): synthetic C3D markers of the
// analytic stroke (1 mm noise, three gaps) processed as measured markers are; every step runs
// and writes what the next one reads; the recovered poses follow the analytic stroke; the
// solver's loads table has one row per step; on land the arm's periodic stroke does no net
// work; the vertical impulse check is jointWork's definition, and Allrun prints the ballast the
// stroke supports.
#include "dictionaryIO.hpp"
#include "jointLoads/armCase.hpp"
#include "kinematicsSettings.hpp"
#include "readKinematicsTables.hpp"
#include "scullingMotion.hpp"
#include "tinyTutorial.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

using namespace aqua;
using namespace aqua::test;
namespace fs = std::filesystem;

TEST(scullingTutorial, tinyCaseEndToEnd)
{
    TempDir dir;
    const TinyTutorialRun tiny = runTinyTutorial(dir.path(), "swimming/sculling");
    const fs::path& c = tiny.caseDir;
    const CommandResult& r = tiny.result;
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("Allrun: done"), std::string::npos) << r.output;

    for (const char* log : {"makeMannequin", "processKinematics.markers", "processKinematics", "scanToMesh", "computeSkinWeights",
                            "animateBoundary", "pisoFoamLike", "inverseDynamics", "jointWork"})
    {
        const fs::path f = c / ("log." + std::string(log));
        ASSERT_TRUE(fs::exists(f)) << f;
        EXPECT_NE(readText(f).find("\nEnd\n"), std::string::npos) << f;
    }
    for (const char* f : {"markers/sculling.c3d", "constant/landmarks", "constant/skeleton", "constant/polyMesh/points",
                          "constant/skinWeights", "constant/kinematics/poses.dat", "constant/kinematics/landmarks.trc",
                          "constant/motion/transforms.dat", "postProcessing/animateBoundary/quality.dat",
                          "2.4/U", "2.4/polyMesh/points", "postProcessing/jointWork/summary.dat"})
    {
        EXPECT_TRUE(fs::exists(c / f)) << f;
    }
    for (const char* s : {"waterSupine", "waterSitting", "land"})
    {
        for (const char* j : {"wrist", "elbow", "shoulder"})
        {
            EXPECT_TRUE(fs::exists(c / "postProcessing/inverseDynamics" / s / (std::string(j) + ".dat"))) << s << j;
        }
        EXPECT_TRUE(fs::exists(c / "postProcessing/jointWork" / s / "cycles.dat")) << s;
    }

    // the recording as a measured one: read back, its gaps filled, filtered, GH fitted
    const std::string kinLog = readText(c / "log.processKinematics");
    EXPECT_NE(kinLog.find("Read 301 frames of 10 markers at 100 Hz"), std::string::npos) << kinLog;
    EXPECT_NE(kinLog.find("Filled 3 gaps (19 marker-frames)"), std::string::npos) << kinLog;
    EXPECT_NE(kinLog.find("Glenohumeral centre by sphere fit"), std::string::npos) << kinLog;
    EXPECT_NE(readText(c / "log.processKinematics.markers").find("Markers placed at the landmarks of ./constant/landmarks"),
              std::string::npos);

    // the recovered poses against the analytic stroke (away from the filter's ends): the markers
    // sit on the mannequin's own landmarks, so the rest frames agree and only the noise, the
    // filled gaps and the filter remain. The upper arm's Z follows US (METHOD.md section 1),
    // which the elbow flexion moves relative to the humerus: of that frame only the origin (GH,
    // here by the sphere fit) and the Y axis (the humerus's line) ride on the upper arm.
    const KinematicsSettings stroke = readKinematicsSettings(readDictionary(c / "system/strokeDict", c), c);
    const ScullingMotion analytic(stroke.skeleton, stroke.sculling);
    const SegmentKinematics K = readKinematicsTables(c / "constant/kinematics");
    ASSERT_EQ(K.nFrames(), 301u);
    // Allrun's gaps (EL:40:6, US:150:8, M3:220:5), filled by splines: their frames, and 3 on each side, apart
    auto nearGap = [](std::size_t f)
    {
        for (const auto& [first, n] : {std::pair<int, int>{40, 6}, {150, 8}, {220, 5}})
        {
            if (int(f) >= first - 3 && int(f) < first + n + 3) return true;
        }
        return false;
    };
    double worstAngle[2] = {0, 0}, worstOrigin[2] = {0, 0};     // away from the gaps, near them
    for (std::size_t f = 20; f + 20 < K.nFrames(); ++f)
    {
        const auto exact = analytic.poses(K.time[f]);
        for (const Segment s : {Segment::thorax, Segment::upperArm, Segment::forearm, Segment::hand})
        {
            const Pose& m = K[s].M[f];
            const Pose& a = exact[static_cast<std::size_t>(s)];
            const double angle = s == Segment::upperArm
                ? std::acos(std::clamp(a.block<3, 1>(0, 1).dot(m.block<3, 1>(0, 1)), -1.0, 1.0))
                : std::acos(std::clamp(0.5 * ((a.topLeftCorner<3, 3>().transpose() * m.topLeftCorner<3, 3>()).trace() - 1),
                                       -1.0, 1.0));
            const int g = nearGap(f) ? 1 : 0;
            worstAngle[g] = std::max(worstAngle[g], angle * 180 / M_PI);
            worstOrigin[g] = std::max(worstOrigin[g], (m.topRightCorner<3, 1>() - a.topRightCorner<3, 1>()).norm());
        }
    }
    std::cout << "recovered poses: within " << worstAngle[0] << " deg and " << worstOrigin[0]
              << " m of the analytic stroke away from the gaps, " << worstAngle[1] << " deg and " << worstOrigin[1]
              << " m near them\n";
    EXPECT_LT(worstAngle[0], 2.0);      // measured 1.0 (noise through the 6 Hz filter)
    EXPECT_LT(worstOrigin[0], 0.008);   // measured 0.0055 (the upper arm's: GH of the sphere fit)
    EXPECT_LT(worstAngle[1], 5.0);      // measured 2.9 (the wrist's 8-frame gap in the fastest sweep)
    EXPECT_LT(worstOrigin[1], 0.01);    // measured 0.0066

    // the solver's loads: one row per step at t = k deltaT
    const Dictionary control = readDictionary(c / "system/controlDict", c);
    const double deltaT = control.get<double>("deltaT");
    const long nSteps = std::lround(control.get<double>("endTime") / deltaT);
    ASSERT_EQ(nSteps, 120);
    for (const char* patch : {"thorax", "upperArm", "forearm", "hand", "body"})
    {
        const NamedTable t = readNamedTable(c / "postProcessing/hydroLoads/0" / (std::string(patch) + ".dat"));
        ASSERT_EQ(long(t.rows.size()), nSteps) << patch;
        for (long k = 0; k < nSteps; ++k)
        {
            EXPECT_NEAR(t.rows[std::size_t(k)][t.col("time [s]")], double(k + 1) * deltaT, 1e-9) << patch << k;
            EXPECT_TRUE(std::isfinite(t.rows[std::size_t(k)][t.col("force.y [N]")])) << patch << k;
        }
    }

    // one stroke analysed, the second; on land the periodic stroke's net work is about zero
    // (the recovered motion is periodic only to the noise) and the power balance closes
    const fs::path summary = c / "postProcessing/jointWork/summary.dat";
    const NamedTable cycles = readNamedTable(c / "postProcessing/jointWork/waterSitting/cycles.dat");
    ASSERT_EQ(cycles.rows.size(), 1u);
    EXPECT_NEAR(cycles.rows[0][cycles.col("start [s]")], 1.2, 1e-7);
    const double landPos = summaryValue(summary, "land", "Wpos", "total");
    const double landNeg = summaryValue(summary, "land", "Wneg", "total");
    EXPECT_GT(landPos, 0);
    EXPECT_LT(std::abs(landPos + landNeg), 0.05 * landPos) << landPos << ' ' << landNeg;
    EXPECT_LT(summaryValue(summary, "land", "balanceResidual", "arm"), 1e-6);

    // the vertical impulse check: both arms' impulse over the stroke against (m g - B) T of
    // jointWorkDict's ballast (0.5 kg, B = 0), and the ballast it supports as Allrun prints it
    const double impulse = cycles.rows[0][cycles.col("verticalImpulse [N s]")];
    const double need = 0.5 * 9.81 * 1.2;
    EXPECT_NEAR(cycles.rows[0][cycles.col("impulseGap [%]")], 100 * (impulse - need) / need, 1e-4);
    EXPECT_GT(impulse, 0) << "the stroke lifts";
    char supports[64];
    std::snprintf(supports, sizeof supports, "supports a ballast of %.3f kg", impulse / 1.2 / 9.81);
    EXPECT_NE(r.output.find(supports), std::string::npos) << supports << '\n' << r.output;

    ASSERT_EQ(run("cd " + c.string() + " && ./Allclean").exitCode, 0);
    for (const char* f : {"0", "0.1", "2.4", "markers", "postProcessing", "constant/polyMesh", "constant/kinematics",
                          "log.pisoFoamLike", "system/runSettings", "system/meshResolution"})
    {
        EXPECT_FALSE(fs::exists(c / f)) << f;
    }
    EXPECT_TRUE(fs::exists(c / "0.orig/U"));
    EXPECT_TRUE(fs::exists(c / "system/strokeDict"));
}
