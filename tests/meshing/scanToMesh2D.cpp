// scanToMesh's 2D mode on the Schäfer-Turek channel dictionary of tutorials/validation/cylinder2D:
// the prisms fill the channel minus the cylinder, the patches are those of the blockMesh case,
// and OpenFOAM's checkMesh accepts the mesh.
#include "dictionaryIO.hpp"
#include "scanToMesh.hpp"
#include "scanToMesh2D.hpp"
#include "testHelpers.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <sstream>

using namespace aqua;

TEST(ScanToMesh2D, schaeferTurekChannel)
{
    test::TempDir dir;
    test::writeMinimalSystem(dir.path());
    const auto dictFile = std::filesystem::path(AQUA_SOURCE_DIR) / "tutorials/validation/cylinder2D/system/scanToMeshDict";
    const Domain2DSettings s = readDomain2D(readDictionary(dictFile).subDict("domain2D"));
    std::ostringstream log;
    runScanToMesh2D(dir.path(), s, WriteOptions{}, log);
    SCOPED_TRACE(log.str());

    const PolyMesh mesh = PolyMesh::read(dir / "constant/polyMesh");
    const MeshGeometry g = mesh.geometry();
    double volume = 0;
    for (double v : g.cellVolumes) volume += v;
    const double D = 0.1, H = 0.01;
    // The cylinder is a polygon of n edges of at most 4 mm: area within 0.05 % of the circle's.
    EXPECT_NEAR(volume / ((2.2 * 0.41 - std::numbers::pi * D * D / 4) * H), 1, 5e-4);
    for (const char* name : {"inlet", "outlet", "walls", "cylinder", "frontAndBack"})
    {
        ASSERT_GE(mesh.findPatch(name), 0) << name;
    }
    auto area = [&](const char* name)
    {
        const PolyPatch& p = mesh.patches[std::size_t(mesh.findPatch(name))];
        double a = 0;
        for (label f = p.start; f < p.start + p.size; ++f) a += mag(g.faceAreas[std::size_t(f)]);
        return a;
    };
    EXPECT_NEAR(area("inlet"), 0.41 * H, 1e-12);
    EXPECT_NEAR(area("outlet"), 0.41 * H, 1e-12);
    EXPECT_NEAR(area("walls"), 2 * 2.2 * H, 1e-12);
    EXPECT_NEAR(area("cylinder") / (std::numbers::pi * D * H), 1, 1e-3);
    EXPECT_EQ(mesh.patches[std::size_t(mesh.findPatch("frontAndBack"))].type, "empty");
    EXPECT_EQ(mesh.patches[std::size_t(mesh.findPatch("cylinder"))].type, "wall");
    const MeshReport r = meshReport(mesh, {});
    EXPECT_EQ(r.nFailedChecks, 0);
    EXPECT_LT(r.maxNonOrth, 45);
    EXPECT_GT(r.nCells, 3000);
    EXPECT_LT(r.nCells, 40000);

    if (test::openfoamInstalled())
    {
        const auto check = test::runOpenFOAM("checkMesh -case " + dir.path().string());
        EXPECT_NE(check.output.find("Mesh OK."), std::string::npos) << check.output;
    }
}
