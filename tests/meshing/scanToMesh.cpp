// scanToMesh end to end on small meshes: the default mannequin (40,000 triangles) in a coarse
// volume mesh (patches per segment, segment volumes, checkMesh quality, OpenFOAM's
// checkMesh), the coarse mannequin (6,000 triangles) in a coarser one (every boundary face
// on its box side or on the body, the segments by the joints' planes and nearest bones) and
// a sphere scan in mm from another tool.
#include "bodySegments.hpp"
#include "boxMesh.hpp"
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

//- Write system/scanToMeshDict (`dict` after the header) and run scanToMesh on `caseDir`.
MeshReport runCase(const test::TempDir& caseDir, const std::string& dict, std::ostream& log)
{
    test::writeText(caseDir / "system/scanToMeshDict", header + dict);
    const ScanToMeshSettings settings = readScanToMeshDict(readDictionary(caseDir / "system/scanToMeshDict"), caseDir.path());
    return runScanToMesh(caseDir.path(), settings, WriteOptions{}, log);
}

//- The same for a case of `surface` alone, written as binary STL `file` in `unitsPerMetre`.
MeshReport runSurfaceCase(const test::TempDir& caseDir, const TriSurface& surface, const std::string& file, double unitsPerMetre,
                          const std::string& dict, std::ostream& log)
{
    test::writeMinimalSystem(caseDir.path());
    std::filesystem::create_directories(caseDir / "constant");
    test::writeBinaryStl(caseDir / file, surface, unitsPerMetre);
    return runCase(caseDir, dict, log);
}

double readVolume(const Dictionary& d, const char* segment)
{
    return d.subDict(segment).get<Dimensioned<double>>("volume").value;
}

//- Distance (m) from x to the segment [a, b].
double segmentDistance(const Vector& x, const Vector& a, const Vector& b)
{
    const double s = std::clamp(dot(x - a, b - a) / magSqr(b - a), 0.0, 1.0);
    return mag(x - (a + s * (b - a)));
}

//- Distance (m) from x to the triangle (a, b, c) (Ericson, Real-Time Collision Detection, 5.1.5).
double triangleDistance(const Vector& x, const Vector& a, const Vector& b, const Vector& c)
{
    const Vector n = cross(b - a, c - a);
    const Vector q = x - dot(x - a, n) / magSqr(n) * n;       // projection onto the plane
    const bool inside = dot(cross(b - a, q - a), n) >= 0 && dot(cross(c - b, q - b), n) >= 0 && dot(cross(a - c, q - c), n) >= 0;
    if (inside) return mag(x - q);
    return std::min({segmentDistance(x, a, b), segmentDistance(x, b, c), segmentDistance(x, c, a)});
}

//- A box side: direction k (0 x, 1 y, 2 z) and whether it is the max side.
using Side = std::pair<int, bool>;

//- Faces of `patch` with a point off the planes of all of `sides` (of the mesh's bounding box).
label facesOffTheSides(const PolyMesh& mesh, const PolyPatch& patch, const std::vector<Side>& sides)
{
    BoundBox box;
    for (const Vector& x : mesh.points) box.add(x);
    label off = 0;
    for (label f = patch.start; f < patch.start + patch.size; ++f)
    {
        bool onASide = false;
        for (const auto& [k, max] : sides)
        {
            bool on = true;
            for (label q : mesh.faces[std::size_t(f)]) on = on && std::abs(mesh.points[std::size_t(q)][k] - (max ? box.max[k] : box.min[k])) < 1e-9;
            onASide = onASide || on;
        }
        if (!onASide) ++off;
    }
    return off;
}

//- Distance (m) from a face centre of `patch` to `surface`, the largest over the patch.
double farthestFromSurface(const PolyMesh& mesh, const MeshGeometry& g, const PolyPatch& patch, const TriSurface& surface)
{
    double farthest = 0;
    for (label f = patch.start; f < patch.start + patch.size; ++f)
    {
        double d = 1e300;
        for (const auto& t : surface.triangles)
        {
            d = std::min(d, triangleDistance(g.faceCentres[std::size_t(f)], surface.points[t[0]], surface.points[t[1]], surface.points[t[2]]));
        }
        farthest = std::max(farthest, d);
    }
    return farthest;
}

//- The UV sphere (radius r at the origin, nu x nv quads, poles on z, three points per
//  triangle and the seam's points a rounding error apart) of the pocket below.
TriSurface seamedSphere(double r, int nu, int nv)
{
    auto point = [&](int i, int j)
    {
        const double t = M_PI * j / nv, p = 2 * M_PI * i / nu;
        return Vector{r * std::sin(t) * std::cos(p), r * std::sin(t) * std::sin(p), r * std::cos(t)};
    };
    TriSurface s;
    auto add = [&](const Vector& a, const Vector& b, const Vector& c)
    {
        const label n = label(s.points.size());
        s.points.insert(s.points.end(), {a, b, c});
        s.triangles.push_back({n, n + 1, n + 2});
    };
    for (int j = 0; j < nv; ++j)
    {
        for (int i = 0; i < nu; ++i)
        {
            if (j > 0) add(point(i, j), point(i + 1, j + 1), point(i + 1, j));
            if (j < nv - 1) add(point(i, j), point(i, j + 1), point(i + 1, j + 1));
        }
    }
    return s;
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

// A sphere in a 2 m box: Mesh_3's ODT smoothing left a point of the fluid's boundary
// inside the box, 0.06 m from a side (an interior point marked a surface point when its
// projection failed), and the pocket's faces went to the body patch. Every face of the
// box's patch must lie on a side and every body face on the sphere.
TEST(ScanToMesh, sphereInBoxBoundaryFacesOnTheirSurfaces)
{
    test::TempDir dir;
    std::ostringstream log;
    const MeshReport r = runSurfaceCase(dir, seamedSphere(0.15, 24, 12), "constant/ball.stl", 1,
        "surface constant/ball.stl;\nlengthUnit m;\n"
        "domain { size (2 2 2); patches { walls { type wall; sides (xMin xMax yMin yMax zMin zMax); } } }\n"
        "mesh { bodySize 0.03; farSize 0.3; gradation 0.3; }\n", log);
    SCOPED_TRACE(log.str());
    EXPECT_EQ(r.nFailedChecks, 0);
    const PolyMesh mesh = PolyMesh::read(dir / "constant/polyMesh");
    ASSERT_EQ(mesh.patches.size(), 2u);
    EXPECT_EQ(facesOffTheSides(mesh, mesh.patches[0], {{0, false}, {0, true}, {1, false}, {1, true}, {2, false}, {2, true}}), 0);
    const TriSurface repaired = readSurface(dir / "constant/triSurface/repaired.stl", 1);
    const MeshGeometry g = mesh.geometry();
    EXPECT_LT(farthestFromSurface(mesh, g, mesh.patches[1], repaired), 0.015);
    EXPECT_NEAR(r.bodyArea / surfaceArea(repaired), 1, 0.05);
    double fluid = 0;
    for (double v : g.cellVolumes) fluid += v;
    EXPECT_NEAR(fluid, 8 - volumeIntegrals(repaired).volume, 0.05 * volumeIntegrals(repaired).volume);
}

// The coarse mannequin in a coarse mesh of the 3 m cube with five box patches: the patches'
// names, types and order follow the dictionary, every box patch's face lies on its sides'
// planes and every body patch's face on the body, in its segment.
TEST(ScanToMesh, coarseMannequinBoundaryFacesOnTheirSurfaces)
{
    test::TempDir dir;
    const Mannequin m{MannequinParameters{}};
    const TriSurface body = meshImplicitSurface(
        ImplicitSurface{[&](const Vector& x) { return m.value(x); }, m.inside(), m.boundingRadius()}, 6000);
    writeMannequinFiles(dir.path(), m, body);
    test::writeMinimalSystem(dir.path());
    std::ostringstream log;
    const MeshReport r = runCase(dir,
        "surface constant/triSurface/body.stl;\nlengthUnit m;\nskeleton constant/skeleton;\n"
        "domain { size (3 3 3); patches { inlet { type patch; sides (xMin); } outlet { type patch; sides (xMax); }\n"
        "  floor { type wall; sides (yMin); } top { type symmetryPlane; sides (yMax); } sides { type wall; sides (zMin zMax); } } }\n"
        "mesh { bodySize 0.04; farSize 0.5; gradation 0.3; thicknessCells 1.5; }\n", log);
    SCOPED_TRACE(log.str());
    // A valid mesh; checkMesh's quality thresholds (skewness 4) are not asked of this deliberately
    // coarse one: CGAL's refinement is not reproducible, and one CI run repaired a point of the
    // boundary and ended with a skewness of 4.14 (this test is about where the faces go).
    EXPECT_GT(r.minVolume, 0);
    EXPECT_LT(r.maxNonOrth, 70);

    // Patches in the dictionary's names and types, box sides first in the order of the sides.
    const PolyMesh mesh = PolyMesh::read(dir / "constant/polyMesh");
    const std::vector<std::pair<std::string, std::string>> expected{{"inlet", "patch"}, {"outlet", "patch"},
        {"floor", "wall"}, {"top", "symmetryPlane"}, {"sides", "wall"},
        {"thorax", "wall"}, {"upperArm", "wall"}, {"forearm", "wall"}, {"hand", "wall"}};
    ASSERT_EQ(mesh.patches.size(), expected.size());
    for (std::size_t p = 0; p < expected.size(); ++p)
    {
        EXPECT_EQ(mesh.patches[p].name, expected[p].first);
        EXPECT_EQ(mesh.patches[p].type, expected[p].second) << expected[p].first;
        EXPECT_GT(mesh.patches[p].size, 0) << expected[p].first;
    }

    // Box patches: every point of every face on the plane of one of the patch's sides.
    const std::vector<std::vector<Side>> sidesOf{{{0, false}}, {{0, true}}, {{1, false}}, {{1, true}}, {{2, false}, {2, true}}};
    label boxFaces = 0;
    for (std::size_t p = 0; p < sidesOf.size(); ++p)
    {
        EXPECT_EQ(facesOffTheSides(mesh, mesh.patches[p], sidesOf[p]), 0) << mesh.patches[p].name << ": faces off its sides' planes";
        boxFaces += mesh.patches[p].size;
    }

    // Body patches: every face centre on the repaired surface (within half the body size:
    // the facets are chords of the curved skin), in the segment the joints' planes give
    // and, away from the planes, nearest its own bone.
    const TriSurface repaired = readSurface(dir / "constant/triSurface/repaired.stl", 1);
    const SegmentChain chain = segmentChain(readSkeleton(readDictionary(dir / "constant/skeleton")));
    const std::array<Vector, 4> joint{chain.joints[0].plane.point, chain.joints[1].plane.point, chain.joints[2].plane.point,
                                      chain.distalTip};
    const MeshGeometry g = mesh.geometry();
    label bodyFaces = 0;
    for (int s = 0; s < nSegments; ++s)
    {
        const PolyPatch& patch = mesh.patches[sidesOf.size() + std::size_t(s)];
        EXPECT_LT(farthestFromSurface(mesh, g, patch, repaired), 0.02) << patch.name << ": a face centre away from the body";
        bodyFaces += patch.size;
        if (s == 0) continue;
        label wrongSide = 0, wrongBone = 0;
        for (label f = patch.start; f < patch.start + patch.size; ++f)
        {
            const Vector& c = g.faceCentres[std::size_t(f)];
            // The segments distal to the shoulder: past their proximal joint's plane.
            const Plane& proximal = chain.joints[std::size_t(s - 1)].plane;
            if (dot(c - proximal.point, proximal.normal) < -1e-9) ++wrongSide;
            bool nearAPlane = false;
            for (const auto& j : chain.joints) nearAPlane = nearAPlane || std::abs(dot(c - j.plane.point, j.plane.normal)) < 0.04;
            if (nearAPlane) continue;
            int nearest = 1;
            for (int b = 2; b < nSegments; ++b)
            {
                if (segmentDistance(c, joint[std::size_t(b - 1)], joint[std::size_t(b)])
                    < segmentDistance(c, joint[std::size_t(nearest - 1)], joint[std::size_t(nearest)])) nearest = b;
            }
            if (nearest != s) ++wrongBone;
        }
        EXPECT_EQ(wrongSide, 0) << patch.name << ": faces proximal to its joint's plane";
        EXPECT_EQ(wrongBone, 0) << patch.name << ": faces away from the joints' planes nearer another arm bone";
    }
    EXPECT_EQ(boxFaces + bodyFaces, mesh.nFaces() - mesh.nInternalFaces());
    EXPECT_NEAR(r.bodyArea / surfaceArea(repaired), 1, 0.05);
    double fluid = 0;
    for (double v : g.cellVolumes) fluid += v;
    EXPECT_NEAR(fluid, 27 - volumeIntegrals(repaired).volume, 0.08 * volumeIntegrals(repaired).volume);
}

TEST(ScanToMesh, sphereScanInMillimetresWithoutSkeleton)
{
    AQUA_REQUIRE_OPENFOAM();
    test::TempDir dir;
    std::ostringstream log;
    const MeshReport r = runSurfaceCase(dir, test::sphere(0.1, {5, 5, 5}, 40, 20), "ball.stl", 1000,
        "surface ball.stl;\nlengthUnit mm;\nrepair { targetEdgeLength 0.02; }\n"
        "domain { size (1 0.8 0.8); patches { all { type patch; sides (xMin xMax yMin yMax zMin zMax); } } }\n"
        "mesh { bodySize 0.02; farSize 0.2; gradation 0.5; optimisation (odt perturb exude); }\n", log);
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

TEST(ScanToMesh, theReportFindsACellMuchSmallerThanItsNeighbour)
{
    // Two cells along x whose sizes differ 1000 times (simpleGrading): no check of checkMesh
    // fails, but the small cell sets the Courant number: the report names it (the mesh is not
    // scanToMesh's, so nothing is merged).
    BoxMeshSpec spec;
    spec.max = {2, 1, 1};
    spec.nCells = {2, 1, 1};
    spec.grading = {1e-3, 1, 1};
    const MeshReport r = meshReport(makeBoxMesh(spec), {});
    EXPECT_NEAR(r.minVolumeRatio, 1e-3, 1e-9);
    EXPECT_TRUE(r.minVolumeRatioAt.x < 0.01 || r.minVolumeRatioAt.x > 1.99) << r.minVolumeRatioAt.x;   // the small cell
    std::ostringstream os;
    printMeshReport(os, r);
    // thickness V / sum|S_f| of cells 2/1.001 and 2e-3/1.001 m long, 1 m square
    const double a = 2 / 1.001, b = 2e-3 / 1.001;
    EXPECT_NEAR(r.minThicknessRatio, (b / (2 + 4 * b)) / (a / (2 + 4 * a)), 1e-12);
    EXPECT_TRUE(r.minThicknessRatioAt.x > 1.99) << r.minThicknessRatioAt.x;
    EXPECT_NE(os.str().find("Warning: the cell at ("), std::string::npos) << os.str();
    EXPECT_NE(os.str().find("200.96 times thinner than a neighbour"), std::string::npos) << os.str();

    spec.grading = {1, 1, 1};
    std::ostringstream even;
    printMeshReport(even, meshReport(makeBoxMesh(spec), {}));
    EXPECT_EQ(even.str().find("Warning"), std::string::npos) << even.str();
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
