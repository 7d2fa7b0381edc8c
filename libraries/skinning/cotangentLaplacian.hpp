// The cotangent Laplacian of a triangulated surface and its lumped mass (METHOD.md section 2;
// Pinkall & Polthier 1993, as libigl's cotmatrix and massmatrix(barycentric)):
//     W_ij = (cot alpha_ij + cot beta_ij) / 2   for the edge ij (alpha, beta the angles
//                                               opposite it; one term on a boundary edge)
//     W_ii = -sum_j W_ij                        (so W annihilates constants exactly)
//     M_ii = (area of the triangles at i) / 3   (m^2)
// The cotangents are computed as (u . v) / |u x v|, which is scale-invariant (W does not
// change when the surface is scaled, M scales by the square).
#pragma once

#include "vector.hpp"

#include <Eigen/SparseCore>

#include <array>
#include <span>
#include <vector>

namespace aqua
{

using SparseMatrix = Eigen::SparseMatrix<double>;

//- W (#V by #V, dimensionless) and the diagonal of M (#V, m^2) of the triangles `tris`
//  (#F, indices into `points`, #V, m).
void cotangentLaplacian
(
    std::span<const Vector> points,
    std::span<const std::array<int, 3>> tris,
    SparseMatrix& W,
    std::vector<double>& M
);

} // namespace aqua
