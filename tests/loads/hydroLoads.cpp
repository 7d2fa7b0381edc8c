// Tests of hydroLoads (libraries/loads/hydroLoads.hpp): the centre of pressure and moments of a
// known wrench; on a small Schaefer-Turek cylinder case run by pisoFoamLike, the function object
// and the standalone utility agree exactly at written times, the power equals F . U_wall for a
// wall moving uniformly, and the forces and moments equal OpenFOAM v1912's `forces` function
// object on the same fields within 1e-6 relative; bad settings name the file and keyword.
#include "hydroLoads.hpp"
#include "hydroLoadsTable.hpp"
#include "testHelpers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <sstream>

using namespace aqua;
using namespace aqua::test;
namespace fs = std::filesystem;

namespace
{

const std::string bin = AQUA_BIN_DIR;

//- Data rows of a tab/space table ('#' lines skipped; "(" and ")" read as blanks).
std::vector<std::vector<double>> rows(const fs::path& file)
{
    std::vector<std::vector<double>> r;
    std::istringstream is(readText(file));
    std::string line;
    while (std::getline(is, line))
    {
        if (line.empty() || line[0] == '#') continue;
        for (char& c : line) if (c == '(' || c == ')') c = ' ';
        std::istringstream ls(line);
        std::vector<double> v;
        double x;
        while (ls >> x) v.push_back(x);
        r.push_back(v);
    }
    return r;
}

std::vector<std::string> dataLines(const fs::path& file)
{
    std::vector<std::string> r;
    std::istringstream is(readText(file));
    std::string line;
    while (std::getline(is, line)) if (!line.empty() && line[0] != '#') r.push_back(line);
    return r;
}

void setEntry(const fs::path& file, const std::string& key, const std::string& value)
{
    std::string t = readText(file);
    t = std::regex_replace(t, std::regex("\\n" + key + "\\s+[^;\\n]*;"), "\n" + key + " " + value + ";");
    writeText(file, t);
}

//- A small copy of the Schaefer-Turek cylinder case (meshed by OpenFOAM's blockMesh), inlet
//  0.3 m/s, the cylinder moving at Uw (a fixedValue), 10 steps of 0.005 s written every 5.
void makeCylinderCase(const fs::path& c, const std::string& Uw)
{
    const fs::path tut = fs::path(AQUA_SOURCE_DIR) / "tutorials/validation/cylinder2D";
    fs::create_directories(c);
    fs::copy(tut / "system", c / "system", fs::copy_options::recursive);
    fs::copy(tut / "constant", c / "constant", fs::copy_options::recursive);
    fs::copy(tut / "0.orig", c / "0", fs::copy_options::recursive);
    for (const auto& [k, v] : std::vector<std::pair<std::string, std::string>>{
             {"nC", "9"}, {"nR", "6"}, {"nL", "5"}, {"nB", "5"}, {"nT", "5"}, {"nD", "12"}})
    {
        setEntry(c / "system/blockMeshDict", k, v);
    }
    std::string U = readText(c / "0/U");
    U = std::regex_replace(U, std::regex("inlet\\s*\\{[^}]*\\}"), "inlet { type fixedValue; value uniform (0.3 0 0); }");
    U = std::regex_replace(U, std::regex("cylinder\\s*\\{[^}]*\\}"), "cylinder { type fixedValue; value uniform " + Uw + "; }");
    writeText(c / "0/U", U);
    std::string cd = readText(c / "system/controlDict");
    cd = cd.substr(0, cd.find("\nfunctions"));
    writeText(c / "system/controlDict", cd +
        "\nfunctions\n{\n    hydroLoadsRun { type hydroLoads; patches (cylinder walls); rho rhoInf; rhoInf 1000; "
        "CofR (0.2 0.2 0.005); }\n}\n");
    setEntry(c / "system/controlDict", "endTime", "0.05");
    setEntry(c / "system/controlDict", "writeInterval", "0.025");
}

} // namespace

TEST(hydroLoads, centreOfPressureAndMoments)
{
    HydroLoads l;
    l.pressureForce = Vector{0, -2, 0};
    l.viscousForce = Vector{0, -1, 0};
    const Vector point{0.5, 7, -0.25};                  // a point of the line of action
    l.pressureMoment = cross(point, l.pressureForce);
    l.viscousMoment = cross(point, l.viscousForce);
    l.centroid = Vector{1, 2, 3};
    const Vector cop = l.centreOfPressure();            // on the line x = 0.5, z = -0.25, nearest y = 2
    EXPECT_NEAR(cop.x, 0.5, 1e-15);
    EXPECT_NEAR(cop.y, 2, 1e-15);
    EXPECT_NEAR(cop.z, -0.25, 1e-15);
    const Vector m = l.momentAbout(point);
    EXPECT_NEAR(mag(m), 0, 1e-15);
    HydroLoads zero;
    EXPECT_TRUE(std::isnan(zero.centreOfPressure().x));
}

TEST(hydroLoads, segmentFrameColumns)
{
    // frame: rotated 90 degrees about Z (X_s = Y, Y_s = -X), origin (1 2 3)
    HydroLoads l;
    l.name = "forearm";
    l.pressureForce = Vector{3, 0, 0};
    l.pressureMoment = Vector{0, 0, 1};
    l.centroid = Vector{1, 2, 3};
    l.hasFrame = true;
    l.frame << 0, -1, 0, 1,
               1, 0, 0, 2,
               0, 0, 1, 3,
               0, 0, 0, 1;
    HydroLoadsSettings s;
    const std::vector<std::string> cols = hydroLoadsColumns(l);
    std::istringstream is(hydroLoadsRow(0.5, l, s));
    std::vector<double> v;
    double x;
    while (is >> x) v.push_back(x);
    ASSERT_EQ(v.size(), cols.size());
    auto at = [&](const std::string& c)
    {
        const auto it = std::find(cols.begin(), cols.end(), c);
        EXPECT_NE(it, cols.end()) << c;
        return v[std::size_t(it - cols.begin())];
    };
    // moment about the origin o = (1 2 3): M - o x F = (0 0 1) - (0 9 -6) = (0 -9 7)
    EXPECT_NEAR(at("momentOrigin.y [N m]"), -9, 1e-14);
    EXPECT_NEAR(at("momentOrigin.z [N m]"), 7, 1e-14);
    // in the segment's axes: F_s = R^T F = (0 -3 0), M_s = R^T (0 -9 7) = (-9 0 7)
    EXPECT_NEAR(at("scs.force.y [N]"), -3, 1e-14);
    EXPECT_NEAR(at("scs.force.x [N]"), 0, 1e-14);
    EXPECT_NEAR(at("scs.momentOrigin.x [N m]"), -9, 1e-14);
    EXPECT_NEAR(at("scs.momentOrigin.z [N m]"), 7, 1e-14);
    // line of action: F x M / |F|^2 = (0 -1/3 0) + l (1 0 0); nearest the centroid: (1 -1/3 0)
    EXPECT_NEAR(at("centreOfPressure.x [m]"), 1, 1e-14);
    EXPECT_NEAR(at("centreOfPressure.y [m]"), -1.0 / 3, 1e-14);
    // relative to o in the segment's axes: R^T ((1 -1/3 0) - (1 2 3)) = R^T (0 -7/3 -3) = (-7/3 0 -3)
    EXPECT_NEAR(at("scs.centreOfPressure.x [m]"), -7.0 / 3, 1e-14);
    EXPECT_NEAR(at("scs.centreOfPressure.z [m]"), -3, 1e-14);
    EXPECT_NEAR(at("power [W]"), 0, 0);
}

TEST(hydroLoads, utilityEqualsFunctionObjectOnAMovingMesh)
{
    // The cylinder case with the whole mesh oscillating (OpenFOAM's solidBody syntax): the
    // utility reads each time's polyMesh/points and agrees with the solver's function object.
    AQUA_REQUIRE_OPENFOAM();
    TempDir dir;
    const fs::path c = dir / "cylinder";
    makeCylinderCase(c, "(0 0 0)");
    std::string U = readText(c / "0/U");
    U = std::regex_replace(U, std::regex("cylinder\\s*\\{[^}]*\\}"),
                           "cylinder { type movingWallVelocity; value uniform (0 0 0); }");
    writeText(c / "0/U", U);
    writeText(c / "constant/dynamicMeshDict",
        "FoamFile { version 2.0; format ascii; class dictionary; object dynamicMeshDict; }\n"
        "dynamicFvMesh dynamicMotionSolverFvMesh;\nmotionSolver solidBody;\n"
        "solidBodyMotionFunction oscillatingLinearMotion;\n"
        "oscillatingLinearMotionCoeffs { amplitude (0.002 0.001 0); omega 40; }\n");
    std::string fvSolution = readText(c / "system/fvSolution");
    const auto solvers = fvSolution.find('{', fvSolution.find("\nsolvers"));
    ASSERT_NE(solvers, std::string::npos);
    fvSolution.insert(solvers + 1, "\n    \"pcorr.*\" { solver PCG; preconditioner DIC; tolerance 1e-9; relTol 0; }\n");
    writeText(c / "system/fvSolution", fvSolution);
    CommandResult r = runOpenFOAM("blockMesh -case " + c.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    r = run(bin + "/pisoFoamLike -case " + c.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    ASSERT_TRUE(fs::exists(c / "0.05/polyMesh/points")) << r.output;

    r = run(bin + "/hydroLoads -case " + c.string() + " -time 0.025:");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const fs::path fo = c / "postProcessing/hydroLoadsRun/0";
    const fs::path ut = c / "postProcessing/hydroLoads/0.025";
    for (const char* patch : {"cylinder", "walls", "body"})
    {
        const auto a = dataLines(fo / (std::string(patch) + ".dat"));
        const auto b = dataLines(ut / (std::string(patch) + ".dat"));
        ASSERT_EQ(a.size(), 10u) << patch;
        ASSERT_EQ(b.size(), 2u) << patch;
        EXPECT_EQ(a[4], b[0]) << patch;
        EXPECT_EQ(a[9], b[1]) << patch;
    }
    // The moving cylinder does work on the water; the water's power on it is not zero.
    const HydroLoadsTable cyl = readHydroLoadsTable(ut / "cylinder.dat");
    EXPECT_GT(std::abs(cyl.power[1]), 0.0);
}

TEST(hydroLoads, functionObjectUtilityAndOpenFOAM)
{
    AQUA_REQUIRE_OPENFOAM();
    TempDir dir;
    const fs::path c = dir / "cylinder";
    const std::string Uw = "(0.02 -0.01 0)";
    makeCylinderCase(c, Uw);
    CommandResult r = runOpenFOAM("blockMesh -case " + c.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    r = run(bin + "/pisoFoamLike -case " + c.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("hydroLoadsRun (hydroLoads)"), std::string::npos) << r.output;
    const fs::path fo = c / "postProcessing/hydroLoadsRun/0";
    ASSERT_EQ(dataLines(fo / "cylinder.dat").size(), 10u);

    r = run(bin + "/hydroLoads -case " + c.string() + " -time 0.025:");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const fs::path ut = c / "postProcessing/hydroLoads/0.025";
    for (const char* patch : {"cylinder", "walls", "body"})
    {
        const auto a = dataLines(fo / (std::string(patch) + ".dat"));
        const auto b = dataLines(ut / (std::string(patch) + ".dat"));
        ASSERT_EQ(b.size(), 2u) << patch;
        EXPECT_EQ(a[4], b[0]) << patch;         // t = 0.025: identical text
        EXPECT_EQ(a[9], b[1]) << patch;         // t = 0.05
    }

    // the power of a uniformly moving wall is F . Uw; the body sums the patches
    const HydroLoadsTable cyl = readHydroLoadsTable(ut / "cylinder.dat");
    const HydroLoadsTable walls = readHydroLoadsTable(ut / "walls.dat");
    const HydroLoadsTable body = readHydroLoadsTable(ut / "body.dat");
    for (std::size_t i = 0; i < 2; ++i)
    {
        const double P = cyl.force[i].dot(Eigen::Vector3d(0.02, -0.01, 0));
        EXPECT_NEAR(cyl.power[i], P, 1e-12 * cyl.force[i].norm()) << i;
        EXPECT_GT(std::abs(cyl.power[i]), 0.0);
        EXPECT_EQ(walls.power[i], 0.0);      // walls at rest
        EXPECT_LT((body.force[i] - cyl.force[i] - walls.force[i]).norm(), 1e-12 * body.force[i].norm());
    }

    // OpenFOAM's forces on the same fields (pisoFoam -postProcess reads them)
    std::string cd = readText(c / "system/controlDict");
    cd = cd.substr(0, cd.find("\nfunctions"));
    writeText(c / "system/controlDict", cd +
        "\nfunctions\n{\n    forces1 { type forces; libs (\"libforces.so\"); patches (cylinder); rho rhoInf; "
        "rhoInf 1000; CofR (0 0 0); writeControl timeStep; }\n}\n");
    r = runOpenFOAM("pisoFoam -postProcess -case " + c.string() + " -time 0.025:");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const auto of = rows(c / "postProcessing/forces1/0/force.dat");
    const auto om = rows(c / "postProcessing/forces1/0/moment.dat");
    const auto ours = rows(ut / "cylinder.dat");
    ASSERT_EQ(of.size(), 2u);
    ASSERT_EQ(om.size(), 2u);
    double worst = 0;
    for (std::size_t i = 0; i < 2; ++i)
    {
        ASSERT_EQ(of[i].size(), 10u);
        EXPECT_NEAR(of[i][0], ours[i][0], 1e-12);
        // ours: pressure 1-3, viscous 4-6, total 7-9, moment (origin) 10-12, momentCofR 13-15
        // OpenFOAM: total 1-3, pressure 4-6, viscous 7-9
        const double Fscale = std::sqrt(ours[i][7] * ours[i][7] + ours[i][8] * ours[i][8] + ours[i][9] * ours[i][9]);
        const double Mscale = std::sqrt(ours[i][10] * ours[i][10] + ours[i][11] * ours[i][11] + ours[i][12] * ours[i][12]);
        ASSERT_GT(Fscale, 0.1);
        ASSERT_GT(Mscale, 0.01);
        for (int k = 0; k < 3; ++k)
        {
            const double e[] = {std::abs(of[i][1 + k] - ours[i][7 + k]) / Fscale,
                                std::abs(of[i][4 + k] - ours[i][1 + k]) / Fscale,
                                std::abs(of[i][7 + k] - ours[i][4 + k]) / Fscale,
                                std::abs(om[i][1 + k] - ours[i][10 + k]) / Mscale};
            for (const double x : e) worst = std::max(worst, x);
        }
    }
    std::cout << "hydroLoads vs OpenFOAM forces: max relative difference " << worst << '\n';
    EXPECT_LT(worst, 1e-6);
}

TEST(hydroLoads, badSettings)
{
    TempDir dir;
    const fs::path c = dir / "case";
    writeText(c / "constant/transportProperties", "FoamFile { version 2.0; format ascii; class dictionary; object transportProperties; }\nnu 1e-6;\n");
    writeText(c / "system/hydroLoadsDict", "FoamFile { version 2.0; format ascii; class dictionary; object hydroLoadsDict; }\npatches (hand);\nrho rho;\nrhoInf 1000;\n");
    std::string source;
    try
    {
        readStandaloneHydroLoadsSettings(c, source);
        ADD_FAILURE() << "no error";
    }
    catch (const FatalIOError& e)
    {
        const std::string m = e.what();
        EXPECT_NE(m.find("hydroLoadsDict"), std::string::npos) << m;
        EXPECT_NE(m.find("rhoInf"), std::string::npos) << m;
    }
    writeText(c / "system/hydroLoadsDict", "FoamFile { version 2.0; format ascii; class dictionary; object hydroLoadsDict; }\npatches (hand);\n");
    try
    {
        readStandaloneHydroLoadsSettings(c, source);
        ADD_FAILURE() << "no error";
    }
    catch (const FatalIOError& e)
    {
        const std::string m = e.what();
        EXPECT_NE(m.find("transportProperties"), std::string::npos) << m;
        EXPECT_NE(m.find("rho"), std::string::npos) << m;
    }
}
