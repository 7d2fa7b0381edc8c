#include "triSurface.hpp"

#include <algorithm>
#include <map>
#include <numeric>

namespace aqua
{

void BoundBox::add(const Vector& p)
{
    min = {std::min(min.x, p.x), std::min(min.y, p.y), std::min(min.z, p.z)};
    max = {std::max(max.x, p.x), std::max(max.y, p.y), std::max(max.z, p.z)};
}

bool BoundBox::contains(const Vector& p) const
{
    return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y && p.z >= min.z && p.z <= max.z;
}

BoundBox boundBox(const TriSurface& s)
{
    BoundBox b;
    for (const Vector& p : s.points) b.add(p);
    return b;
}

double triangleArea(const TriSurface& s, std::size_t t)
{
    const auto& f = s.triangles[t];
    return 0.5 * mag(cross(s.points[f[1]] - s.points[f[0]], s.points[f[2]] - s.points[f[0]]));
}

double surfaceArea(const TriSurface& s)
{
    double a = 0;
    for (std::size_t t = 0; t < s.triangles.size(); ++t) a += triangleArea(s, t);
    return a;
}

namespace
{

label findRoot(std::vector<label>& parent, label i)
{
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
}

} // namespace

SurfaceTopology surfaceTopology(const TriSurface& s)
{
    SurfaceTopology topo;
    // Undirected edge (a < b) -> uses: +1 for a->b, -1 for b->a, and the count.
    struct Use { int count = 0; int direction = 0; };
    std::map<std::pair<label, label>, Use> edges;
    for (const auto& f : s.triangles)
    {
        for (int k = 0; k < 3; ++k)
        {
            const label a = f[k], b = f[(k + 1) % 3];
            Use& u = edges[{std::min(a, b), std::max(a, b)}];
            ++u.count;
            u.direction += a < b ? 1 : -1;
        }
    }
    bool found = false;
    auto mark = [&](const std::pair<label, label>& e)
    {
        if (found) return;
        found = true;
        topo.firstDefect = 0.5 * (s.points[e.first] + s.points[e.second]);
    };
    std::vector<label> parent(s.points.size());
    std::iota(parent.begin(), parent.end(), 0);
    for (const auto& [e, u] : edges)
    {
        if (u.count == 1)
        {
            ++topo.nBoundaryEdges;
            mark(e);
            parent[findRoot(parent, e.first)] = findRoot(parent, e.second);
        }
        else if (u.count > 2) { ++topo.nNonManifoldEdges; mark(e); }
        else if (u.direction != 0) { ++topo.nMisorientedEdges; mark(e); }
    }
    // Holes: components of the graph of boundary edges.
    std::vector<char> onRim(s.points.size(), 0);
    for (const auto& [e, u] : edges)
    {
        if (u.count == 1) onRim[e.first] = onRim[e.second] = 1;
    }
    for (std::size_t p = 0; p < s.points.size(); ++p)
    {
        if (onRim[p] && findRoot(parent, label(p)) == label(p)) ++topo.nHoles;
    }
    // Components: union the points of each triangle.
    std::iota(parent.begin(), parent.end(), 0);
    std::vector<char> used(s.points.size(), 0);
    for (const auto& f : s.triangles)
    {
        used[f[0]] = used[f[1]] = used[f[2]] = 1;
        parent[findRoot(parent, f[0])] = findRoot(parent, f[1]);
        parent[findRoot(parent, f[1])] = findRoot(parent, f[2]);
    }
    for (std::size_t p = 0; p < s.points.size(); ++p)
    {
        if (used[p] && findRoot(parent, label(p)) == label(p)) ++topo.nComponents;
    }
    return topo;
}

void scaleSurface(TriSurface& s, double factor)
{
    for (Vector& p : s.points) p *= factor;
}

} // namespace aqua
