// scanToMesh end to end on small meshes: the default mannequin (40,000 triangles) in a coarse
// volume mesh (patches per segment, segment volumes, checkMesh quality, OpenFOAM's
// checkMesh) and a sphere scan in mm from another tool.
#include "dictionaryIO.hpp"
#include "mannequin.hpp"
#include "massProperties.hpp"
#include "meshImplicitSurface.hpp"
#include "polyMesh.hpp"
#include "scanToMesh.hpp"
#include "readSurface.hpp"
#include "surface/shapes.hpp"
#include "testHelpers.hpp"

#include <gtest/gtest.h>

#include <sstream>

using namespace aqua;

namespace
{

const std::string header = "FoamFile { version 2.0; format ascii; class dictionary; object scanToMeshDict; }\n";

//- A case with the default mannequin and a small-mesh dictionary (about 11,000 cells).
void writeMannequinCase(const std::filesystem::path& caseDir)
{
    const Mannequin m{MannequinParameters{}};
    const TriSurface body = meshImplicitSurface(
        ImplicitSurface{[&](const Vector& x) { return m.value(x); }, m.inside(), m.boundingRadius()}, 40000);
    writeMannequinFiles(caseDir, m, body);
    test::writeMinimalSystem(caseDir);
    test::writeText(caseDir / "system/scanToMeshDict", header +
        "surface constant/triSurface/body.stl;\nlengthUnit m;\nskeleton constant/skeleton;\n"
        "domain { size (2.4 2.4 2.4); patches { inlet { type patch; sides (xMin); } outlet { type patch; sides (xMax); }\n"
        "  sides { type wall; sides (yMin yMax zMin zMax); } } }\n"
        "mesh { bodySize 0.03; farSize 0.4; gradation 0.4; }\n");
}

double readVolume(const Dictionary& d, const char* segment)
{
    return d.subDict(segment).get<Dimensioned<double>>("volume").value;
}

} // namespace

TEST(ScanToMesh, defaultMannequinMeshIsValid)
{
    test::TempDir dir;
    writeMannequinCase(dir.path());
    const ScanToMeshSettings settings = readScanToMeshDict(readDictionary(dir / "system/scanToMeshDict"), dir.path());
    std::ostringstream log;
    const MeshReport r = runScanToMesh(dir.path(), settings, WriteOptions{}, log);
    SCOPED_TRACE(log.str());
    EXPECT_GT(r.nCells, 1000);
    EXPECT_LT(r.nCells, 30000);
    EXPECT_LT(r.maxNonOrth, 70);
    EXPECT_GT(r.minVolume, 0);
    EXPECT_EQ(r.nFailedChecks, 0);
    EXPECT_GT(r.minDihedral, 0.5);

    const PolyMesh mesh = PolyMesh::read(dir / "constant/polyMesh");
    for (const char* name : {"inlet", "outlet", "sides", "thorax", "upperArm", "forearm", "hand"})
    {
        const label p = mesh.findPatch(name);
        ASSERT_GE(p, 0) << name;
        EXPECT_GT(mesh.patches[std::size_t(p)].size, 0) << name;
        const std::string type = mesh.patches[std::size_t(p)].type;
        EXPECT_EQ(type, std::string(name) == "inlet" || std::string(name) == "outlet" ? "patch" : "wall") << name;
    }
    EXPECT_EQ(mesh.patches.size(), 7u);
    // The body patches cover the body: their area is the repaired surface's (to the mesh's
    // approximation of the curved skin), and the fluid volume is the box minus the body.
    const TriSurface repaired = readSurface(dir / "constant/triSurface/repaired.stl", 1);
    EXPECT_NEAR(r.bodyArea / surfaceArea(repaired), 1, 0.05);
    const MeshGeometry g = mesh.geometry();
    double fluid = 0;
    for (double v : g.cellVolumes) fluid += v;
    // (the mesh's skin is made of chords of the curved surface: a few per cent of the body's volume)
    EXPECT_NEAR(fluid, 2.4 * 2.4 * 2.4 - volumeIntegrals(repaired).volume, 0.08 * volumeIntegrals(repaired).volume);

    const Dictionary sv = readDictionary(dir / "constant/segmentVolumes");
    const double sum = readVolume(sv, "thorax") + readVolume(sv, "upperArm") + readVolume(sv, "forearm") + readVolume(sv, "hand");
    EXPECT_NEAR(sum / readVolume(sv, "body"), 1, 0.001);
    EXPECT_NEAR(readVolume(sv, "body") / volumeIntegrals(repaired).volume, 1, 1e-5);
    EXPECT_TRUE(std::filesystem::exists(dir / "postProcessing/scanToMesh/report.dat"));

    if (test::openfoamInstalled())
    {
        const auto check = test::runOpenFOAM("checkMesh -case " + dir.path().string());
        EXPECT_NE(check.output.find("Mesh OK."), std::string::npos) << check.output;
    }
}

TEST(ScanToMesh, sphereScanInMillimetresWithoutSkeleton)
{
    AQUA_REQUIRE_OPENFOAM();
    test::TempDir dir;
    test::writeMinimalSystem(dir.path());
    std::filesystem::create_directories(dir / "constant");
    test::writeBinaryStl(dir / "ball.stl", test::sphere(0.1, {5, 5, 5}, 40, 20), 1000);
    test::writeText(dir / "system/scanToMeshDict", header +
        "surface ball.stl;\nlengthUnit mm;\nrepair { targetEdgeLength 0.02; }\n"
        "domain { size (1 0.8 0.8); patches { all { type patch; sides (xMin xMax yMin yMax zMin zMax); } } }\n"
        "mesh { bodySize 0.02; farSize 0.2; gradation 0.5; optimisation (odt perturb exude); }\n");
    const ScanToMeshSettings settings = readScanToMeshDict(readDictionary(dir / "system/scanToMeshDict"), dir.path());
    std::ostringstream log;
    const MeshReport r = runScanToMesh(dir.path(), settings, WriteOptions{}, log);
    SCOPED_TRACE(log.str());
    EXPECT_EQ(r.nFailedChecks, 0);
    EXPECT_LT(r.maxNonOrth, 70);
    ASSERT_EQ(r.patchFaces.size(), 2u);
    EXPECT_EQ(r.patchFaces[1].first, "body");
    EXPECT_NEAR(r.bodyArea / (4 * M_PI * 0.01), 1, 0.05);
    EXPECT_FALSE(std::filesystem::exists(dir / "constant/segmentVolumes"));
    const auto check = test::runOpenFOAM("checkMesh -case " + dir.path().string());
    EXPECT_NE(check.output.find("Mesh OK."), std::string::npos) << check.output;
}

TEST(ScanToMesh, dictionaryErrorsNameTheKeyword)
{
    test::TempDir dir;
    auto expectError = [&](const std::string& body, const std::string& words)
    {
        test::writeText(dir / "system/scanToMeshDict", header + body);
        try
        {
            readScanToMeshDict(readDictionary(dir / "system/scanToMeshDict"), dir.path());
            ADD_FAILURE() << "no error for: " << body;
        }
        catch (const FatalIOError& e)
        {
            EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("scanToMeshDict"), std::string::npos) << e.what();
        }
    };
    expectError("surface a.stl;\nlengthUnit inch;\n", "Unknown length unit \"inch\"");
    expectError("surface a.stl;\n", "lengthUnit");
    expectError("surface a.stl; lengthUnit m;\nmesh { optimisation (perturb smooth); }\n", "Unknown optimisation \"smooth\"");
    expectError("surface a.stl; lengthUnit m;\nmesh { bodySize -1; }\n", "bodySize must be positive");
    expectError("surface a.stl; lengthUnit m;\ndomain { patches { a { type patch; sides (xMin xMax); } } }\n", "is in no patch");
    expectError("surface a.stl; lengthUnit m;\ndomain { patches { a { type inlet; sides (xMin); } } }\n", "inlet");
}
