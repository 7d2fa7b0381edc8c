// Cells much thinner than their neighbours, and their removal by merging.
//
// A cell's thickness is h = V / sum|S_f| (volume over the area of its faces; a regular
// tetrahedron of edge a has h = a / 14.7, a cube of side a h = a / 6). The Courant number of a
// cell scales with 1/h, so one cell far thinner than its neighbours (a sliver CGAL's optimisers
// left, or a tiny cell among normal ones) sets the time step of a whole run, or makes it
// diverge, without failing any of checkMesh's checks: measured on the sphere of
// tutorials/validation/sphereGalilean, a cell of 1/4,600 of its neighbours' volume took the
// Courant number from 150 to 6e10 in 40 steps.
//
// mergeThinCells merges each cell whose thickness is below `minThicknessRatio` times its
// thickest face neighbour's into one of its neighbours (across its largest internal face,
// thick neighbours first): the faces between them are removed and they become one polyhedral
// cell. When the merged cell would share two faces with a cell outside (which the
// upper-triangular face order forbids; a sliver and its neighbour often have a common
// neighbour, the three cells around an edge), that cell joins the merge too, up to 6 cells
// in all; beyond that, or when the merged cell's faces would be more non-orthogonal than
// allowed (merging a sliver moves the centre of its neighbour: measured, 93 degrees unguarded
// on a 1M-cell mesh), the thin cell tries its next neighbour, and one that cannot be merged is
// reported. Points do not move; the boundary is unchanged.
#pragma once

#include "polyMesh.hpp"

#include <vector>

namespace aqua
{

//- Each cell's thickness h = V / sum|S_f| (m).
std::vector<double> cellThickness(const PolyMesh& mesh, const MeshGeometry& geo);

//- Per cell: h / (largest h of its face neighbours); 1 for a cell without internal faces.
std::vector<double> thicknessRatios(const PolyMesh& mesh, const MeshGeometry& geo);

//- Merge the cells of each group into one: group[c] is the new number of cell c (0..nNew-1,
//  every number used). Faces between cells of one group are removed; the rest keep their
//  points, renumbered into upper-triangular order (flipped where owner and neighbour swap).
//  Two cells of different groups may share at most one face after the merge.
void mergeCells(PolyMesh& mesh, const std::vector<label>& group);

struct ThinCellMerge
{
    label nMerged = 0;                  // thin cells merged into a neighbour
    label nRemoved = 0;                 // cells fewer after the merges (a merge may take more than two)
    label nLeft = 0;                    // cells below the ratio that no neighbour could take
    double worstRatioBefore = 1;        // smallest thickness ratio before and after
    double worstRatioAfter = 1;
    std::vector<Vector> mergedAt;       // the merged cells' centres
    std::vector<Vector> leftAt;         // the centres of those left
};

//- Merge the cells thinner than minThicknessRatio times their thickest neighbour, in passes
//  (a cell merged in one pass is not touched again in it) until none is left or a pass
//  merges nothing (at most `maxPasses`). A merge that would raise the non-orthogonality of a
//  face of the merged cell above maxNonOrthogonality degrees (or above the largest it has
//  before, if that is larger) is not made.
ThinCellMerge mergeThinCells(PolyMesh& mesh, double minThicknessRatio, double maxNonOrthogonality = 70,
                             int maxPasses = 10);

} // namespace aqua
