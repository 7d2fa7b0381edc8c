#include "thinCells.hpp"

#include "error.hpp"
#include "renumber.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace aqua
{

namespace
{

//- The internal faces of each cell, in compressed rows (xadj/faces as CellGraph).
struct CellFaces
{
    std::vector<label> start;       // nCells + 1
    std::vector<label> faces;       // internal faces of cell c: faces[start[c] .. start[c+1])
};

CellFaces internalFacesOfCells(const PolyMesh& mesh)
{
    const std::size_t nC = std::size_t(mesh.nCells()), nInt = mesh.neighbour.size();
    CellFaces cf;
    cf.start.assign(nC + 1, 0);
    for (std::size_t f = 0; f < nInt; ++f)
    {
        ++cf.start[std::size_t(mesh.owner[f]) + 1];
        ++cf.start[std::size_t(mesh.neighbour[f]) + 1];
    }
    std::partial_sum(cf.start.begin(), cf.start.end(), cf.start.begin());
    cf.faces.resize(2 * nInt);
    std::vector<label> filled(cf.start.begin(), cf.start.end() - 1);
    for (std::size_t f = 0; f < nInt; ++f)
    {
        cf.faces[std::size_t(filled[std::size_t(mesh.owner[f])]++)] = label(f);
        cf.faces[std::size_t(filled[std::size_t(mesh.neighbour[f])]++)] = label(f);
    }
    return cf;
}

//- The most cells one thin cell is merged with (itself included).
constexpr std::size_t maxGroupCells = 6;

label otherCell(const PolyMesh& mesh, label f, label c)
{
    return mesh.owner[std::size_t(f)] == c ? mesh.neighbour[std::size_t(f)] : mesh.owner[std::size_t(f)];
}

} // namespace


std::vector<double> cellThickness(const PolyMesh& mesh, const MeshGeometry& geo)
{
    std::vector<double> area(std::size_t(mesh.nCells()), 0.0);
    for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    {
        const double a = mag(geo.faceAreas[f]);
        area[std::size_t(mesh.owner[f])] += a;
        if (f < mesh.neighbour.size()) area[std::size_t(mesh.neighbour[f])] += a;
    }
    std::vector<double> h(area.size());
    for (std::size_t c = 0; c < h.size(); ++c) h[c] = geo.cellVolumes[c] / area[c];
    return h;
}


std::vector<double> thicknessRatios(const PolyMesh& mesh, const MeshGeometry& geo)
{
    const std::vector<double> h = cellThickness(mesh, geo);
    std::vector<double> thickest(h.size(), 0.0);
    for (std::size_t f = 0; f < mesh.neighbour.size(); ++f)
    {
        const std::size_t o = std::size_t(mesh.owner[f]), n = std::size_t(mesh.neighbour[f]);
        thickest[o] = std::max(thickest[o], h[n]);
        thickest[n] = std::max(thickest[n], h[o]);
    }
    std::vector<double> ratio(h.size(), 1.0);
    for (std::size_t c = 0; c < h.size(); ++c)
    {
        if (thickest[c] > 0) ratio[c] = h[c] / thickest[c];
    }
    return ratio;
}


void mergeCells(PolyMesh& mesh, const std::vector<label>& group)
{
    const std::size_t nC = std::size_t(mesh.nCells()), nInt = mesh.neighbour.size(), nF = mesh.faces.size();
    AQUA_CHECK(group.size() == nC, "mergeCells: one group number per cell");
    const label nNew = group.empty() ? 0 : *std::max_element(group.begin(), group.end()) + 1;
    std::vector<char> used(std::size_t(nNew), 0);
    for (const label g : group)
    {
        AQUA_CHECK(g >= 0, "mergeCells: negative group number");
        used[std::size_t(g)] = 1;
    }
    AQUA_CHECK(std::find(used.begin(), used.end(), 0) == used.end(), "mergeCells: group numbers 0..n-1 must all be used");

    FaceList faces;
    faces.reserve(nF, mesh.faces.labels().size());
    std::vector<label> owner, neighbour, newFaceOf(nF, -1);
    owner.reserve(nF);
    neighbour.reserve(nInt);
    for (std::size_t f = 0; f < nF; ++f)
    {
        const label o = group[std::size_t(mesh.owner[f])];
        if (f < nInt && group[std::size_t(mesh.neighbour[f])] == o) continue;     // inside a merged cell
        newFaceOf[f] = label(owner.size());
        faces.append(mesh.faces[f]);
        owner.push_back(o);
        if (f < nInt) neighbour.push_back(group[std::size_t(mesh.neighbour[f])]);
    }
    const label nRemoved = label(nInt - neighbour.size());
    for (auto& p : mesh.patches) p.start -= nRemoved;
    for (auto& z : mesh.faceZones)
    {
        std::size_t k = 0;
        for (std::size_t i = 0; i < z.addressing.size(); ++i)
        {
            const label nf = newFaceOf[std::size_t(z.addressing[i])];
            if (nf < 0) continue;
            z.addressing[k] = nf;
            if (!z.flipMap.empty()) z.flipMap[k] = z.flipMap[i];
            ++k;
        }
        z.addressing.resize(k);
        if (!z.flipMap.empty()) z.flipMap.resize(k);
    }
    for (auto& z : mesh.cellZones)
    {
        for (auto& c : z.addressing) c = group[std::size_t(c)];
        std::sort(z.addressing.begin(), z.addressing.end());
        z.addressing.erase(std::unique(z.addressing.begin(), z.addressing.end()), z.addressing.end());
    }
    mesh.faces = std::move(faces);
    mesh.owner = std::move(owner);
    mesh.neighbour = std::move(neighbour);
    mesh.updateCellCount();
    AQUA_CHECK(mesh.nCells() == nNew, "mergeCells: a group without faces");
    // Orient (owner < neighbour) and order the internal faces; checks the topology.
    std::vector<label> identity(static_cast<std::size_t>(nNew));
    std::iota(identity.begin(), identity.end(), 0);
    renumberCells(mesh, identity);
}


ThinCellMerge mergeThinCells(PolyMesh& mesh, double minThicknessRatio, double maxNonOrthogonality, int maxPasses)
{
    ThinCellMerge result;
    for (int pass = 0; pass < maxPasses; ++pass)
    {
        const MeshGeometry geo = mesh.geometry();
        const std::vector<double> ratio = thicknessRatios(mesh, geo);
        if (pass == 0 && !ratio.empty()) result.worstRatioBefore = *std::min_element(ratio.begin(), ratio.end());
        std::vector<label> thin;
        for (std::size_t c = 0; c < ratio.size(); ++c)
        {
            if (ratio[c] < minThicknessRatio) thin.push_back(label(c));
        }
        if (thin.empty()) break;
        std::sort(thin.begin(), thin.end(), [&](label a, label b) { return ratio[std::size_t(a)] < ratio[std::size_t(b)]; });

        const CellFaces cf = internalFacesOfCells(mesh);
        std::vector<label> group(std::size_t(mesh.nCells()));
        std::iota(group.begin(), group.end(), 0);
        // A cell merged, or next to a merge, waits for the next pass: the neighbour sets the
        // duplicate-face check reads are then those of the mesh.
        std::vector<char> locked(group.size(), 0);
        // The cells c and n merge with: c, n, and every cell that would share two faces or more
        // with the merged cell, until each cell outside shares at most one (a sliver and its
        // neighbour often have a common neighbour: the three cells around an edge). Empty when
        // that takes more than maxGroupCells cells or a locked one.
        const auto mergeGroup = [&](label c, label n)
        {
            std::vector<label> cells{c, n};
            for (;;)
            {
                std::vector<label> outside;
                for (const label x : cells)
                {
                    for (label i = cf.start[std::size_t(x)]; i < cf.start[std::size_t(x) + 1]; ++i)
                    {
                        const label y = otherCell(mesh, cf.faces[std::size_t(i)], x);
                        if (std::find(cells.begin(), cells.end(), y) == cells.end()) outside.push_back(y);
                    }
                }
                std::sort(outside.begin(), outside.end());
                std::vector<label> twice;
                for (std::size_t i = 1; i < outside.size(); ++i)
                {
                    if (outside[i] == outside[i - 1] && (twice.empty() || twice.back() != outside[i])) twice.push_back(outside[i]);
                }
                if (twice.empty()) return cells;
                for (const label y : twice)
                {
                    if (locked[std::size_t(y)] || cells.size() >= maxGroupCells) return std::vector<label>();
                    cells.push_back(y);
                }
            }
        };
        // Whether the merged cell's faces with the cells outside stay below maxNonOrthogonality
        // (or below the largest angle they have now, if that is larger). The merged cell's centre
        // is the volume-weighted mean of its cells' centres, which is OpenFOAM's cell centre of
        // the polyhedron (its pyramid decomposition is exact for triangular faces).
        const double cosLimitDefault = std::cos(maxNonOrthogonality * std::numbers::pi / 180);
        const auto keepsNonOrthogonality = [&](const std::vector<label>& cells)
        {
            double volume = 0;
            Vector centre{};
            for (const label x : cells)
            {
                volume += geo.cellVolumes[std::size_t(x)];
                centre += geo.cellVolumes[std::size_t(x)] * geo.cellCentres[std::size_t(x)];
            }
            centre /= volume;
            double worstBefore = 1, worstAfter = 1;      // smallest cosines
            for (const label x : cells)
            {
                for (label i = cf.start[std::size_t(x)]; i < cf.start[std::size_t(x) + 1]; ++i)
                {
                    const label f = cf.faces[std::size_t(i)];
                    const label y = otherCell(mesh, f, x);
                    if (std::find(cells.begin(), cells.end(), y) != cells.end()) continue;
                    const Vector S = mesh.owner[std::size_t(f)] == x ? geo.faceAreas[std::size_t(f)] : -geo.faceAreas[std::size_t(f)];
                    const Vector& cy = geo.cellCentres[std::size_t(y)];
                    const Vector before = cy - geo.cellCentres[std::size_t(x)], after = cy - centre;
                    worstBefore = std::min(worstBefore, dot(before, S) / (mag(before) * mag(S)));
                    worstAfter = std::min(worstAfter, dot(after, S) / (mag(after) * mag(S)));
                }
            }
            return worstAfter >= std::min(cosLimitDefault, worstBefore);
        };
        label merged = 0;
        for (const label c : thin)
        {
            if (locked[std::size_t(c)]) continue;
            // Candidates: the neighbours across the largest faces first, thick ones before thin.
            std::vector<label> options(cf.faces.begin() + cf.start[std::size_t(c)], cf.faces.begin() + cf.start[std::size_t(c) + 1]);
            std::sort(options.begin(), options.end(), [&](label a, label b)
            {
                const bool thinA = ratio[std::size_t(otherCell(mesh, a, c))] < minThicknessRatio;
                const bool thinB = ratio[std::size_t(otherCell(mesh, b, c))] < minThicknessRatio;
                if (thinA != thinB) return thinB;
                return mag(geo.faceAreas[std::size_t(a)]) > mag(geo.faceAreas[std::size_t(b)]);
            });
            for (const label f : options)
            {
                const label n = otherCell(mesh, f, c);
                if (locked[std::size_t(n)]) continue;
                std::vector<label> cells = mergeGroup(c, n);
                if (cells.empty() || !keepsNonOrthogonality(cells)) continue;
                for (const label x : cells)
                {
                    group[std::size_t(x)] = n;
                    for (label i = cf.start[std::size_t(x)]; i < cf.start[std::size_t(x) + 1]; ++i)
                    {
                        locked[std::size_t(otherCell(mesh, cf.faces[std::size_t(i)], x))] = 1;
                    }
                    locked[std::size_t(x)] = 1;
                }
                result.mergedAt.push_back(geo.cellCentres[std::size_t(c)]);
                ++merged;
                result.nRemoved += label(cells.size()) - 1;
                break;
            }
        }
        if (merged == 0) break;
        // Number the groups in the order of their first cell.
        std::vector<label> number(group.size(), -1);
        label next = 0;
        for (std::size_t c = 0; c < group.size(); ++c)
        {
            if (group[c] == label(c)) number[c] = next++;
        }
        for (auto& g : group) g = number[std::size_t(g)];
        mergeCells(mesh, group);
        result.nMerged += merged;
    }
    const MeshGeometry geo = mesh.geometry();
    const std::vector<double> ratio = thicknessRatios(mesh, geo);
    for (std::size_t c = 0; c < ratio.size(); ++c)
    {
        result.worstRatioAfter = std::min(result.worstRatioAfter, ratio[c]);
        if (ratio[c] < minThicknessRatio)
        {
            ++result.nLeft;
            result.leftAt.push_back(geo.cellCentres[c]);
        }
    }
    return result;
}

} // namespace aqua
