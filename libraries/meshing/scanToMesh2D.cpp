#include "scanToMesh2D.hpp"

#include "renumber.hpp"
#include "scanToMesh.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <ostream>

namespace aqua
{

namespace
{

Point2 point2(const Entry& e, const std::vector<double>& v)
{
    if (v.size() != 2) e.fail("Expected 2D points (x y) in " + e.keyword());
    return {v[0], v[1]};
}

std::vector<Point2> readPoints(const Entry& e)
{
    // ((x y) (x y) ...): read as a list of vectors would need three components, so parse the
    // tokens: each point is '(' number number ')'.
    std::vector<Point2> pts;
    const TokenList& t = e.tokens();
    std::size_t i = 0;
    auto isPunct = [&](char c) { return i < t.size() && t[i].isPunct(c); };
    if (isPunct('(')) ++i; else e.fail("Expected a list of points ((x y) ...) for " + e.keyword());
    while (i < t.size() && !isPunct(')'))
    {
        if (!isPunct('(')) e.fail("Expected a point (x y) in " + e.keyword());
        ++i;
        std::vector<double> xy;
        while (i < t.size() && !isPunct(')'))
        {
            if (!t[i].isNumber()) e.fail("Expected numbers in the points of " + e.keyword());
            xy.push_back(t[i].number());
            ++i;
        }
        ++i;
        pts.push_back(point2(e, xy));
    }
    if (pts.size() < 3) e.fail(e.keyword() + " needs at least three points");
    return pts;
}

//- Split every edge into pieces no longer than `size`.
Outline2 split(const std::vector<Point2>& corners, const std::vector<label>& patches, double size)
{
    Outline2 o;
    const std::size_t n = corners.size();
    for (std::size_t i = 0; i < n; ++i)
    {
        const Point2& a = corners[i];
        const Point2& b = corners[(i + 1) % n];
        const int pieces = std::max(1, int(std::ceil(std::hypot(b.x - a.x, b.y - a.y) / size - 1e-9)));
        for (int k = 0; k < pieces; ++k)
        {
            const double s = double(k) / pieces;
            o.points.push_back({a.x + s * (b.x - a.x), a.y + s * (b.y - a.y)});
            o.edgePatches.push_back(patches[i]);
        }
    }
    return o;
}

double signedArea(const Outline2& o)
{
    double a = 0;
    for (std::size_t i = 0; i < o.points.size(); ++i)
    {
        const Point2& p = o.points[i];
        const Point2& q = o.points[(i + 1) % o.points.size()];
        a += 0.5 * (p.x * q.y - q.x * p.y);
    }
    return a;
}

} // namespace

Domain2DSettings readDomain2D(const Dictionary& d)
{
    Domain2DSettings s;
    auto patchIndex = [&](const std::string& name, const std::string& type)
    {
        for (std::size_t i = 0; i < s.patchNames.size(); ++i)
        {
            if (s.patchNames[i] == name) return label(i);
        }
        s.patchNames.push_back(name);
        s.patchTypes.push_back(type);
        return label(s.patchNames.size() - 1);
    };
    const std::vector<std::string> types{"patch", "wall", "symmetryPlane", "symmetry"};
    const Dictionary types2 = d.subOrEmptyDict("patchTypes");
    auto typeOf = [&](const std::string& name)
    {
        return types2.found(name) ? types2.getChoice(name, types) : std::string("wall");
    };
    s.cellSize = d.get<double>("cellSize");
    if (!(s.cellSize > 0)) d.lookupEntry("cellSize").fail("cellSize must be positive");
    s.minAngle = d.getOrDefault<double>("minAngle", 25);
    if (!(s.minAngle > 0 && s.minAngle <= 30)) d.lookupEntry("minAngle").fail("minAngle must be in (0, 30] degrees (Delaunay refinement terminates up to about 30)");
    s.zMin = d.getOrDefault<double>("zMin", 0);
    s.zMax = d.getOrDefault<double>("zMax", 0.01);
    if (!(s.zMax > s.zMin)) d.lookupEntry("zMax").fail("zMax must exceed zMin");
    s.emptyPatch = d.getOrDefault<std::string>("emptyPatch", "frontAndBack");

    const Dictionary& outline = d.subDict("outline");
    const std::vector<Point2> corners = readPoints(outline.lookupEntry("points"));
    const auto names = outline.get<std::vector<std::string>>("patches");
    if (names.size() != corners.size())
    {
        outline.lookupEntry("patches").fail("patches needs one name per edge (" + std::to_string(corners.size()) + ")");
    }
    std::vector<label> edgePatches;
    for (const auto& n : names) edgePatches.push_back(patchIndex(n, typeOf(n)));
    double size = outline.getOrDefault<double>("size", s.cellSize);
    if (!(size > 0)) outline.lookupEntry("size").fail("size must be positive");
    s.outer = split(corners, edgePatches, size);
    if (signedArea(s.outer) < 0) outline.lookupEntry("points").fail("The outline's points must go counter-clockwise");

    if (const Dictionary* holes = d.findDict("holes"))
    {
        for (const auto& e : holes->entries())
        {
            if (!e.isDict()) e.fail("Hole " + e.keyword() + " must be a dictionary");
            const Dictionary& h = e.dict();
            const std::string patch = h.getOrDefault<std::string>("patch", e.keyword());
            const label p = patchIndex(patch, typeOf(patch));
            const double hs = h.get<double>("size");
            if (!(hs > 0)) h.lookupEntry("size").fail("size must be positive");
            const std::string shape = h.getChoice("shape", {"circle", "polygon"});
            Outline2 o;
            if (shape == "circle")
            {
                const Entry& ce = h.lookupEntry("centre");
                const Point2 c = point2(ce, ce.get<std::vector<double>>());
                const double r = h.get<double>("radius");
                if (!(r > 0)) h.lookupEntry("radius").fail("radius must be positive");
                const int n = std::max(8, int(std::ceil(2 * std::numbers::pi * r / hs)));
                for (int k = 0; k < n; ++k)
                {
                    const double a = 2 * std::numbers::pi * k / n;
                    o.points.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
                    o.edgePatches.push_back(p);
                }
            }
            else
            {
                const std::vector<Point2> pc = readPoints(h.lookupEntry("points"));
                o = split(pc, std::vector<label>(pc.size(), p), hs);
            }
            s.holes.push_back(o);
        }
    }
    return s;
}

PolyMesh extrudeTriMesh2D(const TriMesh2D& tri, const Domain2DSettings& s)
{
    const label nP = label(tri.points.size());
    const label nPatch = label(s.patchNames.size());
    PolyMesh mesh;
    for (double z : {s.zMin, s.zMax})
    {
        for (const Point2& p : tri.points) mesh.points.push_back({p.x, p.y, z});
    }
    // Edges -> (triangle, the edge's start in that triangle's counter-clockwise order).
    std::map<std::pair<label, label>, std::vector<std::pair<label, label>>> edges;
    for (label t = 0; t < label(tri.triangles.size()); ++t)
    {
        const auto& f = tri.triangles[std::size_t(t)];
        for (int k = 0; k < 3; ++k)
        {
            const label a = f[k], b = f[(k + 1) % 3];
            edges[{std::min(a, b), std::max(a, b)}].push_back({t, a});
        }
    }
    struct Quad { label owner, neighbour; std::array<label, 4> points; };
    std::vector<Quad> internal;
    std::vector<std::vector<std::array<label, 4>>> boundary{std::size_t(nPatch)};
    std::vector<std::vector<label>> boundaryOwner{std::size_t(nPatch)};
    // The patch of a boundary edge: that of the nearest outline edge to its midpoint.
    std::vector<std::pair<const Outline2*, std::size_t>> outlineEdges;
    for (std::size_t i = 0; i < s.outer.points.size(); ++i) outlineEdges.push_back({&s.outer, i});
    for (const auto& h : s.holes)
    {
        for (std::size_t i = 0; i < h.points.size(); ++i) outlineEdges.push_back({&h, i});
    }
    auto patchOf = [&](const Point2& m)
    {
        double best = 1e300;
        label patch = 0;
        for (const auto& [o, i] : outlineEdges)
        {
            const Point2& a = o->points[i];
            const Point2& b = o->points[(i + 1) % o->points.size()];
            const double dx = b.x - a.x, dy = b.y - a.y;
            const double t = std::clamp(((m.x - a.x) * dx + (m.y - a.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
            const double d = std::hypot(m.x - a.x - t * dx, m.y - a.y - t * dy);
            if (d < best) { best = d; patch = o->edgePatches[i]; }
        }
        return patch;
    };
    for (const auto& [e, uses] : edges)
    {
        AQUA_CHECK(uses.size() <= 2, "a 2D edge used by more than two triangles");
        // Orientation from the owner: its edge a -> b, quad (a b b' a') points out of it.
        const auto [t0, start0] = uses[0].first < (uses.size() == 2 ? uses[1].first : uses[0].first + 1) ? uses[0] : uses[1];
        const label a = start0, b = a == e.first ? e.second : e.first;
        const std::array<label, 4> q{a, b, b + nP, a + nP};
        if (uses.size() == 2)
        {
            const label t1 = uses[0].first == t0 ? uses[1].first : uses[0].first;
            internal.push_back({t0, t1, q});
        }
        else
        {
            const Point2 m{0.5 * (tri.points[std::size_t(a)].x + tri.points[std::size_t(b)].x),
                           0.5 * (tri.points[std::size_t(a)].y + tri.points[std::size_t(b)].y)};
            const label p = patchOf(m);
            boundary[std::size_t(p)].push_back(q);
            boundaryOwner[std::size_t(p)].push_back(t0);
        }
    }
    std::sort(internal.begin(), internal.end(), [](const Quad& x, const Quad& y)
    {
        return x.owner != y.owner ? x.owner < y.owner : x.neighbour < y.neighbour;
    });
    for (const Quad& q : internal)
    {
        mesh.faces.append(q.points);
        mesh.owner.push_back(q.owner);
        mesh.neighbour.push_back(q.neighbour);
    }
    for (label p = 0; p < nPatch; ++p)
    {
        PolyPatch patch;
        patch.name = s.patchNames[std::size_t(p)];
        patch.type = s.patchTypes[std::size_t(p)];
        patch.start = mesh.nFaces();
        patch.size = label(boundary[std::size_t(p)].size());
        for (std::size_t i = 0; i < boundary[std::size_t(p)].size(); ++i)
        {
            mesh.faces.append(boundary[std::size_t(p)][i]);
            mesh.owner.push_back(boundaryOwner[std::size_t(p)][i]);
        }
        mesh.patches.push_back(patch);
    }
    PolyPatch empty;
    empty.name = s.emptyPatch;
    empty.type = "empty";
    empty.start = mesh.nFaces();
    for (label t = 0; t < label(tri.triangles.size()); ++t)
    {
        const auto& f = tri.triangles[std::size_t(t)];
        const std::array<label, 3> front{f[0], f[2], f[1]};
        const std::array<label, 3> back{f[0] + nP, f[1] + nP, f[2] + nP};
        mesh.faces.append(front);
        mesh.owner.push_back(t);
        mesh.faces.append(back);
        mesh.owner.push_back(t);
    }
    empty.size = mesh.nFaces() - empty.start;
    mesh.patches.push_back(empty);
    mesh.updateCellCount();
    mesh.checkTopology("2D mesh");
    return mesh;
}

ScanToMeshInput readScanToMeshInput(const Dictionary& dict, const std::filesystem::path& caseDir)
{
    ScanToMeshInput in;
    in.twoD = dict.getChoiceOrDefault("mode", {"3D", "2D"}, "3D") == "2D";
    if (in.twoD) in.settings2D = readDomain2D(dict.subDict("domain2D"));
    else in.settings3D = readScanToMeshDict(dict, caseDir);
    return in;
}

void runScanToMesh2D(const std::filesystem::path& caseDir, const Domain2DSettings& s,
                     const WriteOptions& writeOptions, std::ostream& log)
{
    log << "2D mode: outline of " << s.outer.points.size() << " boundary points, " << s.holes.size()
        << " hole(s); cell size " << s.cellSize << " m, min angle " << s.minAngle << " deg; z from "
        << s.zMin << " to " << s.zMax << " m\n";
    const TriMesh2D tri = triMesh2D(s.outer, s.holes, s.cellSize, s.minAngle);
    log << "    " << tri.triangles.size() << " triangles, " << tri.points.size() << " points\n";
    PolyMesh mesh = extrudeTriMesh2D(tri, s);
    renumberCells(mesh, reverseCuthillMcKee(mesh));
    mesh.write(caseDir / "constant/polyMesh", writeOptions);
    log << "Wrote " << (caseDir / "constant/polyMesh").string() << '\n';
    writeMeshReport(caseDir, meshReport(mesh, {}), log);
}

} // namespace aqua
