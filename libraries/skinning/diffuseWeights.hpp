// Smoothing skin weights on the body surface by implicit heat diffusion (METHOD.md section 2):
//     (M - h W) w+ = M w,   h = length^2 (m^2), W and M of cotangentLaplacian.hpp,
// for every influence column at once with one sparse Cholesky factorisation (CHOLMOD). The
// implicit step is unconditionally stable (the thesis' explicit w + h L w is not). Since
// W 1 = 0, the columns still sum to one; values are clamped to [0, 1] and rows renormalised
// afterwards (the cotangent weights of obtuse triangles can undershoot by round-off-sized
// amounts). `steps` repeats the step with the same factor.
#pragma once

#include "vector.hpp"

#include <array>
#include <span>
#include <vector>

namespace aqua
{

//- Diffuse `weights` (#V by nInf, row-major) on the surface (points #V, m; tris #F).
void diffuseWeights
(
    std::span<const Vector> points,
    std::span<const std::array<int, 3>> tris,
    double length,          // m
    int steps,
    std::size_t nInfluences,
    std::vector<double>& weights
);

//- Clamp each row of `weights` (nInfluences per row) to [0, 1] and make it sum to one.
void normaliseRows(std::vector<double>& weights, std::size_t nInfluences);

} // namespace aqua
