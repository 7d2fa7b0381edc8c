// The volume each face sweeps when its points move on straight lines from oldPoints to
// newPoints (m^3, positive when the face moves along its area vector, i.e. out of its owner).
//
// A face is split into triangles about its point average, as the mesh geometry splits it
// (polyMesh.hpp); the apex moves with the average. For a triangle with vertex
// displacements d_a, d_b, d_c, edges e1 = b - a, e2 = c - a and edge displacements
// f1 = d_b - d_a, f2 = d_c - d_a, the area vector along the path is
// S(s) = 1/2 (e1 + s f1) x (e2 + s f2), s in [0, 1], the velocity varies linearly over the
// triangle, and the swept volume is exactly
//     integral_0^1 S(s) ds . (d_a + d_b + d_c)/3
//   = 1/2 [e1 x e2 + (e1 x f2 + f1 x e2)/2 + (f1 x f2)/3] . (d_a + d_b + d_c)/3.
// Neighbouring triangles share their edges' ruled surfaces, so the swept volumes of a cell's
// faces add up to the change of the volume enclosed by its triangulated faces (Reynolds'
// transport theorem): the space conservation law V_new - V_old = sum of swept volumes holds to
// round-off for cells with plane faces (every tetrahedron; any mesh in rigid motion), whose
// volume the mesh geometry computes exactly.
#pragma once

#include "polyMesh.hpp"
#include "vector.hpp"

#include <span>
#include <vector>

namespace aqua
{

//- One swept volume per face into `swept` (resized to faces.size()).
void faceSweptVolumes
(
    const FaceList& faces,
    std::span<const Vector> oldPoints,
    std::span<const Vector> newPoints,
    std::vector<double>& swept
);

} // namespace aqua
