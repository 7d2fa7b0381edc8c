// The cotangent Laplacian annihilates constants at any scale; diffusion keeps a partition of
// unity and converges under refinement.
#include "cotangentLaplacian.hpp"
#include "diffuseWeights.hpp"
#include "skinningTestMeshes.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>

namespace aqua
{
namespace
{

TEST(CotangentLaplacian, AnnihilatesConstantsAtAnyScale)
{
    const test::Surface s = test::cylinderSurface(17, 9, 0.3, -0.5, 0.7);
    for (const double scale : {1.0, 1e8, 1e-8})
    {
        std::vector<Vector> p = s.points;
        for (Vector& x : p) x *= scale;
        SparseMatrix W;
        std::vector<double> M;
        cotangentLaplacian(p, s.tris, W, M);
        const Eigen::VectorXd one = Eigen::VectorXd::Ones(W.rows());
        const Eigen::VectorXd r = W * one;
        EXPECT_LT(r.cwiseAbs().maxCoeff(), 1e-12 * W.cwiseAbs().sum() / static_cast<double>(W.rows())) << "scale " << scale;
        EXPECT_LT((SparseMatrix(W.transpose()) - W).norm(), 1e-12 * W.norm());
        // the mass is the area: 2 pi r L plus the caps
        double area = 0;
        for (const double m : M) area += m;
        const double r0 = 0.3 * scale, L = 1.2 * scale;
        EXPECT_NEAR(area, 17 * r0 * r0 * std::sin(2 * std::numbers::pi / 17) + 2 * 17 * r0 * std::sin(std::numbers::pi / 17) * L,
                    1e-9 * area);
        // x, linear along the axis, is harmonic at the mantle's inner rings (each star is mapped
        // onto itself by a half turn about its radial line, under which x - x_i is odd)
        const Eigen::VectorXd x = Eigen::VectorXd::NullaryExpr(W.rows(), [&](Eigen::Index i) { return p[static_cast<std::size_t>(i)].x; });
        const Eigen::VectorXd lx = W * x;
        for (int i = 17; i < 17 * 9; ++i) EXPECT_LT(std::abs(lx(i)), 1e-10 * scale) << "mantle point " << i;
    }
}

// Weights of a step across a cylinder's middle, diffused over 0.03 m: at the original points the
// result changes by less than 0.02 when the surface is refined twice in each direction.
TEST(DiffuseWeights, PartitionOfUnityAndRefinement)
{
    auto diffused = [](int nAround, int nAlong)
    {
        const test::Surface s = test::cylinderSurface(nAround, nAlong, 0.05, -0.2, 0.2);
        std::vector<double> w(2 * s.points.size());
        for (std::size_t i = 0; i < s.points.size(); ++i)
        {
            const double x = s.points[i].x;
            w[2 * i + 1] = x > 0.02 ? 1 : x < -0.02 ? 0 : (x + 0.02) / 0.04;
            w[2 * i] = 1 - w[2 * i + 1];
        }
        diffuseWeights(s.points, s.tris, 0.03, 1, 2, w);
        return std::make_pair(s, w);
    };
    const auto [coarse, wc] = diffused(24, 20);
    const auto [fine, wf] = diffused(48, 40);
    for (std::size_t i = 0; i < coarse.points.size(); ++i)
    {
        EXPECT_NEAR(wc[2 * i] + wc[2 * i + 1], 1, 1e-14);
        EXPECT_GE(wc[2 * i + 1], 0);
        EXPECT_LE(wc[2 * i + 1], 1);
    }
    double maxDiff = 0, maxChange = 0;
    for (std::size_t i = 0; i + 2 < coarse.points.size(); ++i)
    {
        // coarse ring r, point k is fine ring 2r, point 2k
        const std::size_t r = i / 24, k = i % 24, j = 2 * r * 48 + 2 * k;
        ASSERT_LT(mag(coarse.points[i] - fine.points[j]), 1e-12);
        maxDiff = std::max(maxDiff, std::abs(wc[2 * i + 1] - wf[2 * j + 1]));
        const double x = coarse.points[i].x;
        const double step = x > 0.02 ? 1 : x < -0.02 ? 0 : (x + 0.02) / 0.04;
        maxChange = std::max(maxChange, std::abs(wc[2 * i + 1] - step));
    }
    EXPECT_LT(maxDiff, 0.02);
    EXPECT_GT(maxChange, 0.05) << "the diffusion did smooth the step";
}

} // namespace
} // namespace aqua
