#include "harmonicWeights.hpp"

#include "diffuseWeights.hpp"
#include "error.hpp"
#include "progress.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>

#include <algorithm>
#include <ostream>

namespace aqua
{

std::vector<std::array<label, 2>> meshEdges(const PolyMesh& mesh)
{
    std::vector<std::array<label, 2>> edges;
    edges.reserve(mesh.faces.labels().size());
    for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    {
        const auto face = mesh.faces[f];
        for (std::size_t k = 0; k < face.size(); ++k)
        {
            const label a = face[k], b = face[(k + 1) % face.size()];
            edges.push_back({std::min(a, b), std::max(a, b)});
        }
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    return edges;
}

void harmonicWeights
(
    const PolyMesh& mesh,
    const std::vector<char>& fixed,
    std::size_t m,
    std::vector<double>& weights,
    std::ostream& log
)
{
    const std::size_t n = mesh.points.size();
    AQUA_CHECK(fixed.size() == n && weights.size() == n * m, "one fixed flag and weight row per point");
    Progress progress(log, "Harmonic volume weights", 2.0);
    std::vector<Eigen::Index> freeIndex(n, -1);
    Eigen::Index nFree = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!fixed[i]) freeIndex[i] = nFree++;
    }
    if (nFree == 0) return;
    if (nFree == static_cast<Eigen::Index>(n)) throw FatalError("harmonicWeights: no fixed point (no body and no outer boundary)");

    const auto edges = meshEdges(mesh);
    progress.report(0.05, std::to_string(edges.size()) + " edges");
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(4 * edges.size());
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(nFree, static_cast<Eigen::Index>(m));
    for (const auto& e : edges)
    {
        const std::size_t a = static_cast<std::size_t>(e[0]), b = static_cast<std::size_t>(e[1]);
        const double c = mag(mesh.points[a] - mesh.points[b]);
        const Eigen::Index ia = freeIndex[a], ib = freeIndex[b];
        if (ia >= 0) t.emplace_back(ia, ia, c);
        if (ib >= 0) t.emplace_back(ib, ib, c);
        if (ia >= 0 && ib >= 0)
        {
            t.emplace_back(ia, ib, -c);
            t.emplace_back(ib, ia, -c);
        }
        else if (ia >= 0)
        {
            for (std::size_t j = 0; j < m; ++j) rhs(ia, static_cast<Eigen::Index>(j)) += c * weights[b * m + j];
        }
        else if (ib >= 0)
        {
            for (std::size_t j = 0; j < m; ++j) rhs(ib, static_cast<Eigen::Index>(j)) += c * weights[a * m + j];
        }
    }
    Eigen::SparseMatrix<double> A(nFree, nFree);
    A.setFromTriplets(t.begin(), t.end());
    t = {};
    progress.report(0.15, "preconditioning " + std::to_string(nFree) + " free points");
    Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper,
                             Eigen::IncompleteCholesky<double>> cg;
    cg.setTolerance(1e-11);
    cg.setMaxIterations(static_cast<Eigen::Index>(std::max<std::size_t>(1000, n)));
    cg.compute(A);
    if (cg.info() != Eigen::Success) throw FatalError("harmonicWeights: the incomplete Cholesky factorisation failed");
    Eigen::MatrixXd x(nFree, static_cast<Eigen::Index>(m));
    for (std::size_t j = 0; j < m; ++j)
    {
        x.col(static_cast<Eigen::Index>(j)) = cg.solve(rhs.col(static_cast<Eigen::Index>(j)));
        if (cg.info() != Eigen::Success)
        {
            throw FatalError("harmonicWeights: conjugate gradients did not converge (" + std::to_string(cg.iterations())
                             + " iterations, residual " + std::to_string(cg.error()) + "): a region of the mesh touches "
                             "no body point and no outer boundary point");
        }
        progress.report(0.2 + 0.8 * static_cast<double>(j + 1) / static_cast<double>(m),
                        "influence " + std::to_string(j + 1) + " of " + std::to_string(m) + ": "
                        + std::to_string(cg.iterations()) + " iterations");
    }
    for (std::size_t i = 0; i < n; ++i)
    {
        if (freeIndex[i] < 0) continue;
        for (std::size_t j = 0; j < m; ++j) weights[i * m + j] = x(freeIndex[i], static_cast<Eigen::Index>(j));
    }
    normaliseRows(weights, m);
    progress.report(1.0);
}

} // namespace aqua
