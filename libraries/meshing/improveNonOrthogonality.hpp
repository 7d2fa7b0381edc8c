// Lowering the worst face non-orthogonality of a tetrahedral mesh (OpenFOAM's measure: the
// angle between a face's normal and the line joining its two cells' centroids) by moving
// interior points: Delaunay refinement with sliver removal bounds the tetrahedra's shapes
// but not this angle, which the finite-volume solver needs below about 70 degrees.
//
// Greedy local search: for each face above `target` degrees, each interior point of its two
// cells tries moves towards the centroid of its cells' centroids (smart Laplacian; steps 1,
// 1/2, 1/4) and towards the mirror of the offending centroid; a move is kept only if the
// largest angle over the faces it changes goes down and every cell keeps its orientation.
// Points on the boundary (body and box) never move, so the geometry is unchanged.
#pragma once

#include "tetMeshBoxMinusBody.hpp"

#include <iosfwd>

namespace aqua
{

//- Largest face non-orthogonality (degrees) over the internal faces.
double maxNonOrthogonality(const TetMesh& mesh);

//- Improve `mesh` in place for up to `sweeps` sweeps; returns the largest angle after.
double improveNonOrthogonality(TetMesh& mesh, double target, int sweeps, std::ostream& log);

} // namespace aqua
