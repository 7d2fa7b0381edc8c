#include "diffuseWeights.hpp"

#include "cotangentLaplacian.hpp"
#include "error.hpp"

#include <Eigen/CholmodSupport>

#include <algorithm>

namespace aqua
{

void normaliseRows(std::vector<double>& w, std::size_t m)
{
    for (std::size_t i = 0; i < w.size() / m; ++i)
    {
        double sum = 0;
        for (std::size_t j = 0; j < m; ++j)
        {
            double& x = w[i * m + j];
            x = std::clamp(x, 0.0, 1.0);
            sum += x;
        }
        AQUA_CHECK(sum > 0, "a weight row with a positive entry");
        for (std::size_t j = 0; j < m; ++j) w[i * m + j] /= sum;
    }
}

void diffuseWeights
(
    std::span<const Vector> points,
    std::span<const std::array<int, 3>> tris,
    double length,
    int steps,
    std::size_t m,
    std::vector<double>& weights
)
{
    AQUA_CHECK(weights.size() == points.size() * m, "#V by nInfluences weights");
    if (length <= 0 || steps <= 0) return;
    SparseMatrix W;
    std::vector<double> M;
    cotangentLaplacian(points, tris, W, M);
    const Eigen::Index n = static_cast<Eigen::Index>(points.size());
    // Points in no triangle (M = 0) keep their weights: identity rows.
    SparseMatrix A = -(length * length) * W;
    for (Eigen::Index i = 0; i < n; ++i)
    {
        A.coeffRef(i, i) += M[static_cast<std::size_t>(i)] > 0 ? M[static_cast<std::size_t>(i)] : 1.0;
    }
    A.makeCompressed();
    Eigen::CholmodDecomposition<SparseMatrix> chol;
    chol.compute(A);
    if (chol.info() != Eigen::Success) throw FatalError("diffuseWeights: the surface diffusion matrix is not positive definite");
    Eigen::MatrixXd w(n, static_cast<Eigen::Index>(m));
    for (Eigen::Index i = 0; i < n; ++i)
    {
        for (std::size_t j = 0; j < m; ++j) w(i, static_cast<Eigen::Index>(j)) = weights[static_cast<std::size_t>(i) * m + j];
    }
    Eigen::VectorXd mass(n);
    for (Eigen::Index i = 0; i < n; ++i) mass(i) = M[static_cast<std::size_t>(i)] > 0 ? M[static_cast<std::size_t>(i)] : 1.0;
    for (int s = 0; s < steps; ++s)
    {
        const Eigen::MatrixXd rhs = mass.asDiagonal() * w;
        w = chol.solve(rhs);
    }
    for (Eigen::Index i = 0; i < n; ++i)
    {
        for (std::size_t j = 0; j < m; ++j) weights[static_cast<std::size_t>(i) * m + j] = w(i, static_cast<Eigen::Index>(j));
    }
    normaliseRows(weights, m);
}

} // namespace aqua
