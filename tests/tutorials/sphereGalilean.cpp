// The sphereGalilean tutorial on its tiny O-grid (tutorials/validation/sphereGalilean,
// Allrun -tiny: N = 6, 3,672 hexahedra, 500 steps to t = 10 s): makeSphereOGrid writes a mesh
// that checkPolyMesh (and OpenFOAM's checkMesh, when installed) accepts, in OpenFOAM's face
// order; the fixed sphere in a stream and the sphere moving with its mesh through still fluid
// (solidBody linearMotion) feel the same drag. The drag against 1.09 is the default mesh's
// (README.md): not judged on this mesh.
#include "tinyTutorial.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

using namespace aqua::test;
namespace fs = std::filesystem;

namespace
{

//- results.tsv of the tutorial's compare script: quantity -> value.
std::map<std::string, double> readResults(const fs::path& file)
{
    std::map<std::string, double> values;
    std::ifstream is(file);
    std::string line;
    std::getline(is, line);    // header
    while (std::getline(is, line))
    {
        std::istringstream ls(line);
        std::string key;
        double value;
        if (std::getline(ls, key, '\t') && ls >> value) values[key] = value;
    }
    return values;
}

} // namespace

TEST(sphereGalileanTutorial, tinyOGridFixedAndMovingFeelTheSameDrag)
{
    TempDir dir;
    const TinyTutorialRun tiny = runTinyTutorial(dir.path(), "validation/sphereGalilean");
    const fs::path& c = tiny.caseDir;
    const CommandResult& r = tiny.result;
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("Allrun: done"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("target (moving within 2 % of fixed): met"), std::string::npos) << r.output;

    // the mesh: 6 faces of 6 x 6 columns of cells, in the order and orientation OpenFOAM wants
    const std::string check = readText(c / "run.tiny/mesh/log.checkPolyMesh");
    EXPECT_NE(check.find("Upper triangular ordering OK."), std::string::npos) << check;
    EXPECT_NE(check.find("\nMesh OK.\n"), std::string::npos) << check;
    const auto results = readResults(c / "results.tiny.tsv");
    ASSERT_EQ(results.count("cells"), 1u);
    EXPECT_EQ(int(results.at("cells")) % (6 * 6 * 6), 0);
    EXPECT_NEAR(results.at("sphere_area_m2_exact_3.1416"), M_PI, 0.02 * M_PI);
    if (openfoamInstalled())
    {
        const CommandResult foam = runOpenFOAM("checkMesh -case " + (c / "run.tiny/mesh").string());
        EXPECT_EQ(foam.exitCode, 0) << foam.output;
        EXPECT_NE(foam.output.find("\nMesh OK.\n"), std::string::npos) << foam.output;
    }

    // both runs went to the end, the moving one on a moving mesh
    for (const char* run : {"fixed", "moving"})
    {
        const std::string log = readText(c / "run.tiny" / run / "log.pisoFoamLike");
        EXPECT_NE(log.find("\nEnd\n"), std::string::npos) << run;
        EXPECT_EQ(log.find("Mesh Courant Number") != std::string::npos, std::string(run) == "moving") << run;
    }

    // Galilean invariance: the same drag, its parts too, over t = 5-10 s (measured: 0.04 %
    // apart; the O-grids of README.md are 0.002 % apart or less)
    const double fixed = results.at("cD_fixed_mean_last_5s");
    const double moving = results.at("cD_moving_mean_last_5s");
    EXPECT_GT(fixed, 1.0);
    EXPECT_LT(fixed, 1.4);
    EXPECT_LT(std::abs(results.at("difference_moving_fixed_percent")), 0.2);
    EXPECT_NEAR(moving, fixed, 2e-3 * fixed);
    EXPECT_NEAR(results.at("cD_pressure_moving"), results.at("cD_pressure_fixed"), 2e-3);
    EXPECT_NEAR(results.at("cD_viscous_moving"), results.at("cD_viscous_fixed"), 2e-3);

    // makeSphereOGrid refuses an odd N (the inlet and outlet would not meet on grid lines)
    const CommandResult odd = run("cd " + c.string() + " && ./makeSphereOGrid " + (dir.path() / "odd").string() + " 5");
    EXPECT_NE(odd.exitCode, 0);
    EXPECT_NE(odd.output.find("an even number"), std::string::npos) << odd.output;
    EXPECT_FALSE(fs::exists(dir.path() / "odd/constant/polyMesh"));
}
