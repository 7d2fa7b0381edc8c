#include "boxMesh.hpp"

#include <algorithm>
#include <cmath>

namespace aqua
{

namespace
{

//- Point coordinates along one direction with the given grading (last/first cell size).
std::vector<double> gradedCoordinates(double a, double b, label n, double grading)
{
    std::vector<double> x(std::size_t(n) + 1);
    const double r = n > 1 ? std::pow(grading, 1.0 / double(n - 1)) : 1.0;
    double total = 0, size = 1;
    std::vector<double> sizes(static_cast<std::size_t>(n));
    for (label i = 0; i < n; ++i)
    {
        sizes[std::size_t(i)] = size;
        total += size;
        size *= r;
    }
    x[0] = a;
    double s = 0;
    for (label i = 0; i < n; ++i)
    {
        s += sizes[std::size_t(i)];
        x[std::size_t(i) + 1] = i + 1 == n ? b : a + (b - a) * s / total;
    }
    return x;
}

} // namespace

PolyMesh makeBoxMesh(const BoxMeshSpec& spec)
{
    const label nx = spec.nCells[0], ny = spec.nCells[1], nz = spec.nCells[2];  // (clang 14 cannot capture structured bindings)
    if (nx < 1 || ny < 1 || nz < 1)
    {
        throw FatalError("A box mesh needs at least one cell in each direction");
    }
    for (int d = 0; d < 3; ++d)
    {
        if (!(spec.max[d] > spec.min[d])) throw FatalError("A box mesh needs max > min in each direction");
        if (!(spec.grading[std::size_t(d)] > 0)) throw FatalError("Box mesh grading must be positive");
    }
    for (const auto& s : spec.sides)
    {
        if (std::find(PolyPatch::validTypes().begin(), PolyPatch::validTypes().end(), s.type)
            == PolyPatch::validTypes().end())
        {
            throw FatalError("Unknown patch type " + s.type + " for side " + s.name + "; valid types are "
                           + wordListString(PolyPatch::validTypes()));
        }
    }

    const auto xs = gradedCoordinates(spec.min.x, spec.max.x, nx, spec.grading[0]);
    const auto ys = gradedCoordinates(spec.min.y, spec.max.y, ny, spec.grading[1]);
    const auto zs = gradedCoordinates(spec.min.z, spec.max.z, nz, spec.grading[2]);

    PolyMesh mesh;
    const label px = nx + 1, py = ny + 1;
    auto pt = [&](label i, label j, label k) { return i + px * (j + py * k); };
    auto cell = [&](label i, label j, label k) { return i + nx * (j + ny * k); };
    mesh.points.reserve(std::size_t(px * py * (nz + 1)));
    for (label k = 0; k <= nz; ++k)
        for (label j = 0; j <= ny; ++j)
            for (label i = 0; i <= nx; ++i)
                mesh.points.push_back({xs[std::size_t(i)], ys[std::size_t(j)], zs[std::size_t(k)]});

    // Faces normal to +x, +y, +z at the low corner (i, j, k) of the face.
    auto faceX = [&](label i, label j, label k) { return std::array<label, 4>{pt(i, j, k), pt(i, j + 1, k), pt(i, j + 1, k + 1), pt(i, j, k + 1)}; };
    auto faceY = [&](label i, label j, label k) { return std::array<label, 4>{pt(i, j, k), pt(i, j, k + 1), pt(i + 1, j, k + 1), pt(i + 1, j, k)}; };
    auto faceZ = [&](label i, label j, label k) { return std::array<label, 4>{pt(i, j, k), pt(i + 1, j, k), pt(i + 1, j + 1, k), pt(i, j + 1, k)}; };
    auto reversed = [](std::array<label, 4> f) { std::reverse(f.begin() + 1, f.end()); return f; };

    for (label k = 0; k < nz; ++k)
        for (label j = 0; j < ny; ++j)
            for (label i = 0; i < nx; ++i)
            {
                const label c = cell(i, j, k);
                if (i + 1 < nx) { mesh.faces.append(faceX(i + 1, j, k)); mesh.owner.push_back(c); mesh.neighbour.push_back(cell(i + 1, j, k)); }
                if (j + 1 < ny) { mesh.faces.append(faceY(i, j + 1, k)); mesh.owner.push_back(c); mesh.neighbour.push_back(cell(i, j + 1, k)); }
                if (k + 1 < nz) { mesh.faces.append(faceZ(i, j, k + 1)); mesh.owner.push_back(c); mesh.neighbour.push_back(cell(i, j, k + 1)); }
            }

    // Boundary faces, side by side, grouped into patches by name.
    auto addSide = [&](int side)
    {
        switch (side)
        {
            case 0: for (label k = 0; k < nz; ++k) for (label j = 0; j < ny; ++j) { mesh.faces.append(reversed(faceX(0, j, k))); mesh.owner.push_back(cell(0, j, k)); } break;
            case 1: for (label k = 0; k < nz; ++k) for (label j = 0; j < ny; ++j) { mesh.faces.append(faceX(nx, j, k)); mesh.owner.push_back(cell(nx - 1, j, k)); } break;
            case 2: for (label k = 0; k < nz; ++k) for (label i = 0; i < nx; ++i) { mesh.faces.append(reversed(faceY(i, 0, k))); mesh.owner.push_back(cell(i, 0, k)); } break;
            case 3: for (label k = 0; k < nz; ++k) for (label i = 0; i < nx; ++i) { mesh.faces.append(faceY(i, ny, k)); mesh.owner.push_back(cell(i, ny - 1, k)); } break;
            case 4: for (label j = 0; j < ny; ++j) for (label i = 0; i < nx; ++i) { mesh.faces.append(reversed(faceZ(i, j, 0))); mesh.owner.push_back(cell(i, j, 0)); } break;
            case 5: for (label j = 0; j < ny; ++j) for (label i = 0; i < nx; ++i) { mesh.faces.append(faceZ(i, j, nz)); mesh.owner.push_back(cell(i, j, nz - 1)); } break;
        }
    };
    std::vector<bool> done(6, false);
    for (int s = 0; s < 6; ++s)
    {
        if (done[std::size_t(s)]) continue;
        PolyPatch p;
        p.name = spec.sides[std::size_t(s)].name;
        p.type = spec.sides[std::size_t(s)].type;
        if (p.type != "patch") p.inGroups = {p.type};
        p.start = mesh.nFaces();
        for (int t = s; t < 6; ++t)
        {
            if (spec.sides[std::size_t(t)].name != p.name) continue;
            if (spec.sides[std::size_t(t)].type != p.type)
            {
                throw FatalError("Sides of patch " + p.name + " have different types");
            }
            addSide(t);
            done[std::size_t(t)] = true;
        }
        p.size = mesh.nFaces() - p.start;
        mesh.patches.push_back(std::move(p));
    }
    mesh.updateCellCount();
    mesh.checkTopology("box mesh");
    return mesh;
}

} // namespace aqua
