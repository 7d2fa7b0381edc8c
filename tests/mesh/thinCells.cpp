// libraries/mesh/thinCells.hpp: the thickness V / sum|S_f| of known cells, merging cells into
// polyhedra (volume and boundary kept, topology valid), and the thin-cell merge on meshes with
// a slab of thin cells, hexahedra and tetrahedra.
#include "thinCells.hpp"

#include "boxMesh.hpp"
#include "meshCheck.hpp"
#include "tetMesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

using namespace aqua;

namespace
{

BoxMeshSpec box(label nx, label ny, label nz)
{
    BoxMeshSpec s;
    s.nCells = {nx, ny, nz};
    return s;
}

//- Move the points' x by a piecewise linear map through (xs[i], to[i]).
void mapX(PolyMesh& mesh, const std::vector<double>& xs, const std::vector<double>& to)
{
    for (Vector& p : mesh.points)
    {
        for (std::size_t i = 0; i + 1 < xs.size(); ++i)
        {
            if (p[0] >= xs[i] - 1e-12 && p[0] <= xs[i + 1] + 1e-12)
            {
                const double t = (p[0] - xs[i]) / (xs[i + 1] - xs[i]);
                p[0] = to[i] + t * (to[i + 1] - to[i]);
                break;
            }
        }
    }
}

double totalVolume(const PolyMesh& mesh)
{
    const MeshGeometry g = mesh.geometry();
    return std::accumulate(g.cellVolumes.begin(), g.cellVolumes.end(), 0.0);
}

//- Per patch: number of faces and the sum of their area vectors' magnitudes.
std::vector<std::pair<label, double>> patchAreas(const PolyMesh& mesh)
{
    const MeshGeometry g = mesh.geometry();
    std::vector<std::pair<label, double>> r;
    for (const auto& p : mesh.patches)
    {
        double a = 0;
        for (label f = p.start; f < p.start + p.size; ++f) a += mag(g.faceAreas[std::size_t(f)]);
        r.emplace_back(p.size, a);
    }
    return r;
}

//- Largest non-orthogonality of the internal faces (degrees), checkMesh's.
double maxNonOrthogonality(const PolyMesh& mesh)
{
    return checkMeshQuality(mesh, mesh.geometry()).maxNonOrth;
}

} // namespace

TEST(ThinCells, thicknessIsVolumeOverFaceArea)
{
    const PolyMesh cube = makeBoxMesh(box(1, 1, 1));
    EXPECT_NEAR(cellThickness(cube, cube.geometry())[0], 1.0 / 6, 1e-14);

    // A regular tetrahedron of edge a: h = a / (6 sqrt 6) (V = a^3 / (6 sqrt 2), faces 4 x sqrt(3)/4 a^2)
    const double a = 2;
    const std::vector<Vector> x{{0, 0, 0}, {a, 0, 0}, {a / 2, a * std::sqrt(3.0) / 2, 0},
                                {a / 2, a * std::sqrt(3.0) / 6, a * std::sqrt(2.0 / 3)}};
    std::vector<PolyPatch> patches(1);
    patches[0].name = "walls";
    const PolyMesh tet = polyMeshFromTets(x, {{0, 1, 2, 3}}, patches, [](const auto&) { return label(0); });
    EXPECT_NEAR(cellThickness(tet, tet.geometry())[0], a / (6 * std::sqrt(6.0)), 1e-14);
    EXPECT_EQ(thicknessRatios(tet, tet.geometry())[0], 1.0);      // no neighbour
}

TEST(ThinCells, mergeCellsMakesPolyhedraAndKeepsVolumeAndBoundary)
{
    PolyMesh mesh = makeBoxMesh(box(3, 2, 1));
    const double volume = totalVolume(mesh);
    const auto boundary = patchAreas(mesh);
    // the first two cells of the row y < 0.5 into one, the last two of the other row into one:
    // 6 cells -> 4, each pair of them sharing at most one face
    const MeshGeometry g = mesh.geometry();
    std::vector<label> group(6);
    for (std::size_t c = 0; c < 6; ++c)
    {
        const Vector& x = g.cellCentres[c];
        const int i = int(x[0] * 3), j = int(x[1] * 2);
        group[c] = j == 0 ? (i < 2 ? 0 : 1) : (i < 1 ? 2 : 3);
    }
    mergeCells(mesh, group);
    EXPECT_EQ(mesh.nCells(), 4);
    EXPECT_EQ(mesh.nInternalFaces(), 7 - 2);
    EXPECT_NO_THROW(mesh.checkTopology("merged"));
    EXPECT_NEAR(totalVolume(mesh), volume, 1e-14);
    EXPECT_EQ(patchAreas(mesh), boundary);
    const MeshGeometry m = mesh.geometry();
    const auto big = std::count_if(m.cellVolumes.begin(), m.cellVolumes.end(), [](double v) { return std::abs(v - 1.0 / 3) < 1e-14; });
    EXPECT_EQ(big, 2);

    // The rows of a 2 x 2 mesh merged: the two merged cells would share two faces, which the
    // upper-triangular order forbids
    PolyMesh square = makeBoxMesh(box(2, 2, 1));
    const MeshGeometry sg = square.geometry();
    std::vector<label> rows(4);
    for (std::size_t c = 0; c < 4; ++c) rows[c] = sg.cellCentres[c][1] < 0.5 ? 0 : 1;
    EXPECT_THROW(mergeCells(square, rows), Error);
}

TEST(ThinCells, aSlabOfThinHexahedraIsMergedIntoItsNeighbours)
{
    PolyMesh mesh = makeBoxMesh(box(5, 2, 2));
    mapX(mesh, {0, 0.2, 0.4, 0.6, 0.8, 1}, {0, 0.25, 0.5, 0.505, 0.75, 1});
    const double volume = totalVolume(mesh);
    const auto boundary = patchAreas(mesh);
    const auto before = thicknessRatios(mesh, mesh.geometry());
    EXPECT_LT(*std::min_element(before.begin(), before.end()), 0.05);

    const ThinCellMerge r = mergeThinCells(mesh, 0.1);
    // The slab's 2 x 2 cells, in passes: a thin cell next to an earlier merge takes that merged
    // cell along (it would share two faces with it otherwise), so fewer than 4 merges may do.
    EXPECT_GE(r.nMerged, 1);
    EXPECT_LE(r.nMerged, 4);
    EXPECT_EQ(r.nLeft, 0);
    EXPECT_EQ(mesh.nCells(), 20 - r.nRemoved);
    EXPECT_GT(r.worstRatioAfter, 0.1);
    EXPECT_LT(r.worstRatioBefore, 0.05);
    EXPECT_NEAR(totalVolume(mesh), volume, 1e-14);
    EXPECT_EQ(patchAreas(mesh), boundary);
    EXPECT_NO_THROW(mesh.checkTopology("merged"));
}

TEST(ThinCells, thinTetrahedraAreMergedWithoutDuplicateFaces)
{
    BoxMeshSpec s = box(5, 3, 3);
    PolyMesh mesh = splitHexesIntoTets(makeBoxMesh(s), s);
    mapX(mesh, {0, 0.2, 0.4, 0.6, 0.8, 1}, {0, 0.25, 0.5, 0.51, 0.75, 1});
    const label nBefore = mesh.nCells();
    const double volume = totalVolume(mesh);
    const auto boundary = patchAreas(mesh);
    const auto before = thicknessRatios(mesh, mesh.geometry());
    const auto nThin = std::count_if(before.begin(), before.end(), [](double x) { return x < 0.1; });
    ASSERT_GT(nThin, 0);
    const double nonOrthBefore = maxNonOrthogonality(mesh);

    const ThinCellMerge r = mergeThinCells(mesh, 0.1);
    EXPECT_GT(r.nMerged, 0);
    EXPECT_EQ(mesh.nCells(), nBefore - r.nRemoved);
    EXPECT_GE(r.nRemoved, r.nMerged);
    EXPECT_NEAR(totalVolume(mesh), volume, 1e-13);
    EXPECT_EQ(patchAreas(mesh), boundary);
    EXPECT_NO_THROW(mesh.checkTopology("merged"));      // one face at most between two cells
    const auto after = thicknessRatios(mesh, mesh.geometry());
    EXPECT_EQ(std::count_if(after.begin(), after.end(), [](double x) { return x < 0.1; }), r.nLeft);
    EXPECT_EQ(std::size_t(r.nLeft), r.leftAt.size());
    // No merge raises a face's non-orthogonality above 70 degrees (or above the worst before)
    const double nonOrthAfter = maxNonOrthogonality(mesh);
    EXPECT_LE(nonOrthAfter, std::max(70.0, nonOrthBefore) + 1e-9);
    std::cout << "[ measured ] " << nThin << " thin tetrahedra of " << nBefore << ": " << r.nMerged << " merged (" << r.nRemoved << " cells fewer), "
              << r.nLeft << " left; smallest ratio " << r.worstRatioBefore << " -> " << r.worstRatioAfter
              << "; max non-orthogonality " << nonOrthBefore << " -> " << nonOrthAfter << " deg\n";
    for (const double v : mesh.geometry().cellVolumes) EXPECT_GT(v, 0);
}
