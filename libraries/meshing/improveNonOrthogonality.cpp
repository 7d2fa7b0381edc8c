#include "improveNonOrthogonality.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <ostream>

namespace aqua
{

namespace
{

struct Topology
{
    std::vector<std::array<label, 4>> neighbours;     // per tet, across the face opposite vertex k; -1 boundary
    std::vector<std::vector<label>> pointTets;
    std::vector<char> fixed;                          // points on the boundary
};

Topology topology(const TetMesh& m)
{
    Topology t;
    const std::size_t nT = m.tets.size();
    t.neighbours.assign(nT, {-1, -1, -1, -1});
    t.pointTets.resize(m.points.size());
    t.fixed.assign(m.points.size(), 0);
    std::map<std::array<label, 3>, std::pair<label, int>> open;
    for (std::size_t c = 0; c < nT; ++c)
    {
        for (int k = 0; k < 4; ++k)
        {
            t.pointTets[std::size_t(m.tets[c][std::size_t(k)])].push_back(label(c));
            std::array<label, 3> f{};
            int j = 0;
            for (int i = 0; i < 4; ++i) if (i != k) f[std::size_t(j++)] = m.tets[c][std::size_t(i)];
            std::sort(f.begin(), f.end());
            const auto it = open.find(f);
            if (it == open.end()) open.emplace(f, std::make_pair(label(c), k));
            else
            {
                t.neighbours[c][std::size_t(k)] = it->second.first;
                t.neighbours[std::size_t(it->second.first)][std::size_t(it->second.second)] = label(c);
                open.erase(it);
            }
        }
    }
    for (const auto& [f, ck] : open)
    {
        for (label p : f) t.fixed[std::size_t(p)] = 1;
    }
    return t;
}

Vector centroid(const TetMesh& m, label c)
{
    const auto& t = m.tets[std::size_t(c)];
    return 0.25 * (m.points[std::size_t(t[0])] + m.points[std::size_t(t[1])] + m.points[std::size_t(t[2])] + m.points[std::size_t(t[3])]);
}

double signedVolume(const TetMesh& m, label c)
{
    const auto& t = m.tets[std::size_t(c)];
    const Vector& a = m.points[std::size_t(t[0])];
    return dot(m.points[std::size_t(t[1])] - a, cross(m.points[std::size_t(t[2])] - a, m.points[std::size_t(t[3])] - a)) / 6;
}

//- Non-orthogonality (degrees) of the face of tet c opposite its vertex k (0 on the boundary).
double faceAngle(const TetMesh& m, const Topology& topo, label c, int k)
{
    const label n = topo.neighbours[std::size_t(c)][std::size_t(k)];
    if (n < 0) return 0;
    const auto& t = m.tets[std::size_t(c)];
    std::array<Vector, 3> f;
    int j = 0;
    for (int i = 0; i < 4; ++i) if (i != k) f[std::size_t(j++)] = m.points[std::size_t(t[std::size_t(i)])];
    Vector S = cross(f[1] - f[0], f[2] - f[0]);
    const Vector cc = centroid(m, c);
    if (dot(S, (f[0] + f[1] + f[2]) / 3.0 - cc) < 0) S = -S;
    const Vector d = centroid(m, n) - cc;
    const double cosA = std::clamp(dot(S, d) / (mag(S) * mag(d)), -1.0, 1.0);
    return std::acos(cosA) * 180 / std::numbers::pi;
}

//- Largest angle over the faces of the tets around point p (the faces a move of p changes).
double localWorst(const TetMesh& m, const Topology& topo, label p)
{
    double worst = 0;
    for (label c : topo.pointTets[std::size_t(p)])
    {
        for (int k = 0; k < 4; ++k)
        {
            worst = std::max(worst, faceAngle(m, topo, c, k));
            // Faces of the neighbours change too (their other centroid moved).
            const label n = topo.neighbours[std::size_t(c)][std::size_t(k)];
            if (n < 0) continue;
            for (int kk = 0; kk < 4; ++kk) worst = std::max(worst, faceAngle(m, topo, n, kk));
        }
    }
    return worst;
}

bool orientationsKept(const TetMesh& m, const Topology& topo, label p, const std::vector<double>& sign)
{
    for (label c : topo.pointTets[std::size_t(p)])
    {
        if (!(signedVolume(m, c) * sign[std::size_t(c)] > 0)) return false;
    }
    return true;
}

} // namespace

double maxNonOrthogonality(const TetMesh& mesh)
{
    const Topology topo = topology(mesh);
    double worst = 0;
    for (std::size_t c = 0; c < mesh.tets.size(); ++c)
    {
        for (int k = 0; k < 4; ++k) worst = std::max(worst, faceAngle(mesh, topo, label(c), k));
    }
    return worst;
}

double improveNonOrthogonality(TetMesh& mesh, double target, int sweeps, std::ostream& log)
{
    const Topology topo = topology(mesh);
    std::vector<double> sign(mesh.tets.size());
    for (std::size_t c = 0; c < mesh.tets.size(); ++c) sign[c] = signedVolume(mesh, label(c)) > 0 ? 1 : -1;
    double worst = 0;
    for (int sweep = 0; sweep < sweeps; ++sweep)
    {
        // Faces above the target, worst first.
        std::vector<std::pair<double, std::pair<label, int>>> bad;
        worst = 0;
        for (std::size_t c = 0; c < mesh.tets.size(); ++c)
        {
            for (int k = 0; k < 4; ++k)
            {
                const double a = faceAngle(mesh, topo, label(c), k);
                worst = std::max(worst, a);
                if (a > target && topo.neighbours[c][std::size_t(k)] > label(c)) bad.push_back({a, {label(c), k}});
            }
        }
        log << "    non-orthogonality: max " << worst << " deg, " << bad.size() << " face(s) above " << target << '\n';
        if (bad.empty()) break;
        std::sort(bad.begin(), bad.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
        label moved = 0;
        for (const auto& [angle, face] : bad)
        {
            const label cells[2] = {face.first, topo.neighbours[std::size_t(face.first)][std::size_t(face.second)]};
            for (label c : cells)
            {
                for (label p : mesh.tets[std::size_t(c)])
                {
                    if (topo.fixed[std::size_t(p)]) continue;
                    const Vector start = mesh.points[std::size_t(p)];
                    const double before = localWorst(mesh, topo, p);
                    Vector target2;
                    for (label t : topo.pointTets[std::size_t(p)]) target2 += centroid(mesh, t);
                    target2 /= double(topo.pointTets[std::size_t(p)].size());
                    // Candidates: towards the centroid of the cells' centroids, and the
                    // smaller steps of it, and the point's own centroid of neighbours' vertices.
                    Vector vertexMean;
                    label nv = 0;
                    for (label t : topo.pointTets[std::size_t(p)])
                    {
                        for (label q : mesh.tets[std::size_t(t)]) if (q != p) { vertexMean += mesh.points[std::size_t(q)]; ++nv; }
                    }
                    vertexMean /= double(nv);
                    Vector best = start;
                    double bestWorst = before;
                    for (const Vector& goal : {target2, vertexMean})
                    {
                        for (double step : {1.0, 0.5, 0.25, 0.1})
                        {
                            mesh.points[std::size_t(p)] = start + step * (goal - start);
                            if (!orientationsKept(mesh, topo, p, sign)) continue;
                            const double w = localWorst(mesh, topo, p);
                            if (w < bestWorst - 1e-9) { bestWorst = w; best = mesh.points[std::size_t(p)]; }
                        }
                    }
                    mesh.points[std::size_t(p)] = best;
                    if (!(best == start)) ++moved;
                }
            }
        }
        if (moved == 0) break;
    }
    worst = maxNonOrthogonality(mesh);
    log << "    non-orthogonality after point moves: max " << worst << " deg\n";
    return worst;
}

} // namespace aqua
