#include "cotangentLaplacian.hpp"

#include "error.hpp"

namespace aqua
{

void cotangentLaplacian
(
    std::span<const Vector> points,
    std::span<const std::array<int, 3>> tris,
    SparseMatrix& W,
    std::vector<double>& M
)
{
    const int n = static_cast<int>(points.size());
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(tris.size() * 12);
    M.assign(points.size(), 0.0);
    for (const auto& f : tris)
    {
        for (const int v : f) AQUA_CHECK(v >= 0 && v < n, "triangle indices within the points");
        const Vector e01 = points[f[1]] - points[f[0]], e02 = points[f[2]] - points[f[0]];
        const double area = 0.5 * mag(cross(e01, e02));
        for (const int v : f) M[static_cast<std::size_t>(v)] += area / 3;
        for (int k = 0; k < 3; ++k)
        {
            // the angle at corner k is opposite the edge (i, j)
            const int o = f[k], i = f[(k + 1) % 3], j = f[(k + 2) % 3];
            const Vector u = points[i] - points[o], v = points[j] - points[o];
            const double s = mag(cross(u, v));
            if (s == 0) continue;           // degenerate triangle: no contribution
            const double c = 0.5 * dot(u, v) / s;
            t.emplace_back(i, j, c);
            t.emplace_back(j, i, c);
            t.emplace_back(i, i, -c);
            t.emplace_back(j, j, -c);
        }
    }
    W.resize(n, n);
    W.setFromTriplets(t.begin(), t.end());
}

} // namespace aqua
