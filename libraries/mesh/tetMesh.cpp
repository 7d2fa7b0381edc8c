#include "tetMesh.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace aqua
{

namespace
{

struct TriangleRef
{
    std::array<label, 3> key;   // sorted point labels
    label tet;
    int opposite;               // local index of the tet vertex not on this face
};

//- The triangle of tet t opposite its vertex `opp`, ordered so its normal points away from it.
std::array<label, 3> outwardTriangle
(
    const std::vector<Vector>& pts,
    const std::array<label, 4>& t,
    int opp
)
{
    std::array<label, 3> f;
    int k = 0;
    for (int i = 0; i < 4; ++i) if (i != opp) f[std::size_t(k++)] = t[std::size_t(i)];
    const Vector& a = pts[std::size_t(f[0])];
    const Vector n = cross(pts[std::size_t(f[1])] - a, pts[std::size_t(f[2])] - a);
    if (dot(n, pts[std::size_t(t[std::size_t(opp)])] - a) > 0) std::swap(f[1], f[2]);
    return f;
}

} // namespace

PolyMesh polyMeshFromTets
(
    std::vector<Vector> points,
    const std::vector<std::array<label, 4>>& tets,
    std::vector<PolyPatch> patches,
    const BoundaryClassifier& patchOf
)
{
    std::vector<TriangleRef> tris;
    tris.reserve(tets.size() * 4);
    for (std::size_t t = 0; t < tets.size(); ++t)
    {
        for (int opp = 0; opp < 4; ++opp)
        {
            TriangleRef r;
            int k = 0;
            for (int i = 0; i < 4; ++i) if (i != opp) r.key[std::size_t(k++)] = tets[t][std::size_t(i)];
            std::sort(r.key.begin(), r.key.end());
            r.tet = label(t);
            r.opposite = opp;
            tris.push_back(r);
        }
    }
    std::sort(tris.begin(), tris.end(), [](const TriangleRef& a, const TriangleRef& b)
    {
        return a.key != b.key ? a.key < b.key : a.tet < b.tet;
    });

    struct Internal { label own, nei; std::array<label, 3> face; };
    std::vector<Internal> internal;
    std::vector<std::vector<std::pair<label, std::array<label, 3>>>> boundary(patches.size());
    for (std::size_t i = 0; i < tris.size();)
    {
        const bool shared = i + 1 < tris.size() && tris[i + 1].key == tris[i].key;
        if (shared && i + 2 < tris.size() && tris[i + 2].key == tris[i].key)
        {
            throw FatalError("A triangle is shared by more than two tetrahedra (point labels "
                           + std::to_string(tris[i].key[0]) + " " + std::to_string(tris[i].key[1]) + " "
                           + std::to_string(tris[i].key[2]) + "): the tetrahedral mesh is not valid");
        }
        const TriangleRef& a = tris[i];
        const auto face = outwardTriangle(points, tets[std::size_t(a.tet)], a.opposite);
        if (shared)
        {
            internal.push_back({a.tet, tris[i + 1].tet, face});
            i += 2;
        }
        else
        {
            const label p = patchOf(a.key);
            AQUA_CHECK(p >= 0 && std::size_t(p) < patches.size(), "boundary triangle assigned to no patch");
            boundary[std::size_t(p)].emplace_back(a.tet, face);
            i += 1;
        }
    }
    std::sort(internal.begin(), internal.end(), [](const Internal& a, const Internal& b)
    {
        return a.own != b.own ? a.own < b.own : a.nei < b.nei;
    });

    PolyMesh mesh;
    mesh.points = std::move(points);
    std::size_t nFaces = internal.size();
    for (const auto& b : boundary) nFaces += b.size();
    mesh.faces.reserve(nFaces, 3 * nFaces);
    mesh.owner.reserve(nFaces);
    mesh.neighbour.reserve(internal.size());
    for (const auto& f : internal)
    {
        mesh.faces.append(f.face);
        mesh.owner.push_back(f.own);
        mesh.neighbour.push_back(f.nei);
    }
    for (std::size_t p = 0; p < patches.size(); ++p)
    {
        auto& b = boundary[p];
        std::stable_sort(b.begin(), b.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
        patches[p].start = mesh.nFaces();
        for (const auto& [tet, face] : b)
        {
            mesh.faces.append(face);
            mesh.owner.push_back(tet);
        }
        patches[p].size = mesh.nFaces() - patches[p].start;
    }
    mesh.patches = std::move(patches);
    mesh.updateCellCount();
    mesh.checkTopology("tetrahedral mesh");
    return mesh;
}

PolyMesh splitHexesIntoTets(const PolyMesh& hexMesh, const BoxMeshSpec& spec)
{
    const label nx = spec.nCells[0], ny = spec.nCells[1], nz = spec.nCells[2];  // (clang 14 cannot capture structured bindings)
    const label px = nx + 1, py = ny + 1;
    auto pt = [&](label i, label j, label k) { return i + px * (j + py * k); };
    static constexpr int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    std::vector<std::array<label, 4>> tets;
    tets.reserve(std::size_t(nx) * std::size_t(ny) * std::size_t(nz) * 6);
    for (label k = 0; k < nz; ++k)
        for (label j = 0; j < ny; ++j)
            for (label i = 0; i < nx; ++i)
                for (const auto& perm : perms)
                {
                    std::array<label, 3> ijk{i, j, k};
                    std::array<label, 4> t;
                    t[0] = pt(ijk[0], ijk[1], ijk[2]);
                    for (int s = 0; s < 3; ++s)
                    {
                        ++ijk[std::size_t(perm[s])];
                        t[std::size_t(s) + 1] = pt(ijk[0], ijk[1], ijk[2]);
                    }
                    tets.push_back(t);
                }

    // Patches in the hex mesh's order; a boundary triangle belongs to the side all its points lie on.
    std::vector<PolyPatch> patches;
    for (const auto& p : hexMesh.patches)
    {
        PolyPatch q;
        q.name = p.name;
        q.type = p.type;
        q.inGroups = p.inGroups;
        patches.push_back(q);
    }
    const auto& P = hexMesh.points;
    auto sideOf = [&](const std::array<label, 3>& tri) -> label
    {
        for (int side = 0; side < 6; ++side)
        {
            const int d = side / 2;
            const double v = side % 2 ? spec.max[d] : spec.min[d];
            bool on = true;
            for (label q : tri) on = on && P[std::size_t(q)][d] == v;
            if (on) return hexMesh.findPatch(spec.sides[std::size_t(side)].name);
        }
        return -1;
    };
    return polyMeshFromTets(hexMesh.points, tets, std::move(patches), sideOf);
}

} // namespace aqua
