// Extending weights from the boundary into the volume by the discrete Laplace equation on the
// mesh's edge graph (architecture.md section 6): every free point's weight is the weighted
// mean of its neighbours',
//     sum_j c_ij (w_j - w_i) = 0,    c_ij = |x_j - x_i|  (m)
// (the finite-volume scaling of an edge: a dual-face area ~|e|^2 over the length |e|), with the
// fixed points (the body points at their skin weights, the outer boundary at the world) as
// Dirichlet conditions; points of patches left free have the natural (zero normal gradient)
// condition. All edge coefficients are positive, so the discrete maximum principle holds:
// every free weight lies between the fixed ones (0 <= w <= 1) and, the equation being linear,
// the rows sum to one exactly as the fixed rows do (up to the solver's round-off, removed by
// normaliseRows()). Edges come from the faces' consecutive points (for tetrahedra, all cell
// edges). Solver: conjugate gradients preconditioned by one incomplete Cholesky factorisation
// of the free-free block, shared by every influence (relative residual 1e-11). A sparse direct
// factorisation (CHOLMOD) was measured first: the fill of a 3D Laplacian made it 18 s for 43k
// points with the reference BLAS installed here, and it grows as n^2; the surface diffusion,
// a 2D problem with little fill, keeps CHOLMOD.
#pragma once

#include "polyMesh.hpp"

#include <iosfwd>
#include <vector>

namespace aqua
{

//- `weights` (nPoints x nInfluences, row-major): the rows of points with fixed[i] are the
//  conditions; the other rows are overwritten with the harmonic extension. `log` gets progress.
void harmonicWeights
(
    const PolyMesh& mesh,
    const std::vector<char>& fixed,
    std::size_t nInfluences,
    std::vector<double>& weights,
    std::ostream& log
);

//- The unique edges (i < j) of the mesh's faces.
std::vector<std::array<label, 2>> meshEdges(const PolyMesh& mesh);

} // namespace aqua
