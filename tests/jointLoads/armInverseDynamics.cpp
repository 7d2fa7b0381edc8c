// End-to-end tests of the inverseDynamics application on the synthetic scaption case
// (armCase.hpp): the shoulder force of every scenario and frame satisfies Newton's law for the
// whole arm (sum of m a_C = joint force + weights + buoyancy + water forces) to round-off, the
// normalised columns are 100 F / BW, the .sto copies hold every frame, and bad input ends with
// status 1 naming the file and keyword.
#include "armCase.hpp"
#include "armInverseDynamics.hpp"

#include <gtest/gtest.h>

#include <regex>

#include <sstream>

using namespace aqua;
using namespace aqua::test;
namespace fs = std::filesystem;

namespace
{

const std::string app = std::string(AQUA_BIN_DIR) + "/inverseDynamics";

} // namespace

TEST(inverseDynamicsApp, shoulderForceIsNewtonsLawForTheWholeArm)
{
    TempDir dir;
    const fs::path c = dir / "case";
    makeArmCase(c);
    const CommandResult r = run(app + " -case " + c.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;

    std::ostringstream log;
    const ArmSettings settings = readArmSettings(c);
    const ChainModel model = armChainModel(settings, c, log);
    const SegmentKinematics K = readKinematicsTables(c / "constant/kinematics");
    const std::pair<std::string, Eigen::Vector3d> scenarios[] = {
        {"waterSupine", Eigen::Vector3d(-9.81, 0, 0)}, {"waterSitting", Eigen::Vector3d(0, -9.81, 0)},
        {"land", Eigen::Vector3d(0, -9.81, 0)}};
    for (const auto& [name, g] : scenarios)
    {
        const bool water = name != "land";
        const NamedTable t = readNamedTable(c / "postProcessing/inverseDynamics" / name / "shoulder.dat");
        ASSERT_EQ(t.rows.size(), K.nFrames()) << name;
        double worst = 0;
        for (std::size_t i = 0; i < K.nFrames(); ++i)
        {
            const Eigen::Vector3d expected = armShoulderForce(model, K, i, g, water ? 1000 : 0, water);
            const Eigen::Vector3d F(t.rows[i][t.col("ics.force.x [N]")], t.rows[i][t.col("ics.force.y [N]")],
                                    t.rows[i][t.col("ics.force.z [N]")]);
            worst = std::max(worst, (F - expected).norm() / expected.norm());
            EXPECT_NEAR(t.rows[i][t.col("ics.forceNormalised.y [%BW]")], 100 * F[1] / (70 * 9.81), 1e-9);
        }
        EXPECT_LT(worst, 1e-9) << name;
        const std::string sto = readText(c / "postProcessing/inverseDynamics" / name / "shoulder.sto");
        EXPECT_NE(sto.find("nRows=201"), std::string::npos);
        EXPECT_NE(sto.find("shoulder_jcs_moment_x"), std::string::npos);
    }
    // supine and sitting differ by gravity alone; land has no water and no buoyancy
    EXPECT_TRUE(fs::exists(c / "postProcessing/inverseDynamics/land/wrist.dat"));
    EXPECT_TRUE(fs::exists(c / "postProcessing/inverseDynamics/waterSitting/elbow.sto"));
}

TEST(inverseDynamicsApp, userScenariosAndStillWater)
{
    TempDir dir;
    const fs::path c = dir / "case";
    makeArmCase(c, "bodyMass 60;\nfluidDensity 1025;\nfluidLoads none;\nscenarios { still { gravity (0 -9.81 0); fluid yes; } }\n");
    const CommandResult r = run(app + " -case " + c.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_FALSE(fs::exists(c / "postProcessing/inverseDynamics/land"));
    const NamedTable t = readNamedTable(c / "postProcessing/inverseDynamics/still/shoulder.dat");
    // still water (fluidLoads none): buoyancy and no water wrench; at t = 0.2 s the shoulder
    // force is the sum of m a_C - m g + rho V g
    std::ostringstream log;
    const ArmSettings settings = readArmSettings(c);
    const ChainModel model = armChainModel(settings, c, log);
    const SegmentKinematics K = readKinematicsTables(c / "constant/kinematics");
    const std::size_t i = 10;
    const Eigen::Vector3d expected = armShoulderForce(model, K, i, Eigen::Vector3d(0, -9.81, 0), 1025, false);
    EXPECT_NEAR(t.rows[i][t.col("ics.force.y [N]")], expected[1], 1e-9 * expected.norm());
}

TEST(inverseDynamicsApp, badInput)
{
    TempDir dir;
    const fs::path c = dir / "case";
    makeArmCase(c, "fluidDensity 1000;\n");
    CommandResult r = run(app + " -case " + c.string());
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.output.find("bodyMass"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("inverseDynamicsDict"), std::string::npos) << r.output;

    writeText(c / "system/inverseDynamicsDict", foamHeader("inverseDynamicsDict") + "bodyMass 70;\nfluidLoads cfd;\n");
    r = run(app + " -case " + c.string());
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.output.find("(hydroLoads none)"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("at line 3"), std::string::npos) << r.output;

    writeText(c / "system/inverseDynamicsDict", foamHeader("inverseDynamicsDict") +
              "bodyMass 70;\nscenarios { odd { gravity (0 0 0); fluid no; } }\n");
    r = run(app + " -case " + c.string());
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.output.find("gravity must not be zero"), std::string::npos) << r.output;

    writeText(c / "system/inverseDynamicsDict", foamHeader("inverseDynamicsDict") + "bodyMass 70;\n");
    fs::remove(c / "constant/segmentVolumes");
    r = run(app + " -case " + c.string());
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.output.find("segmentVolumes"), std::string::npos) << r.output;

    makeArmCase(c);
    const std::string volumes = readText(c / "constant/segmentVolumes");
    writeText(c / "constant/segmentVolumes", std::regex_replace(volumes, std::regex(R"(\[0 3 0 0 0 0 0\])"), "[0 2 0 0 0 0 0]"));
    r = run(app + " -case " + c.string());
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.output.find("expected [0 3 0 0 0 0 0]"), std::string::npos) << r.output;

    makeArmCase(c);
    fs::remove(c / "postProcessing/hydroLoads/0/forearm.dat");
    r = run(app + " -case " + c.string());
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.output.find("forearm.dat"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(c / "postProcessing/inverseDynamics"));     // nothing half-written
}
