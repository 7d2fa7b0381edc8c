#include "repairSurface.hpp"

#include "error.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <ostream>
#include <sstream>

namespace aqua
{

namespace
{

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
namespace PMP = CGAL::Polygon_mesh_processing;

std::string str(const Vector& p)
{
    std::ostringstream os;
    os << '(' << p.x << ' ' << p.y << ' ' << p.z << ')';
    return os.str();
}

Vector toVector(const Point& p) { return {p.x(), p.y(), p.z()}; }

//- Points merged (within `distance`, on a grid of that spacing), triangles relabelled.
label mergePoints(TriSurface& s, double distance)
{
    std::map<std::array<double, 3>, label> seen;
    std::vector<label> newLabel(s.points.size());
    std::vector<Vector> kept;
    for (std::size_t p = 0; p < s.points.size(); ++p)
    {
        const Vector& x = s.points[p];
        std::array<double, 3> key{x.x, x.y, x.z};
        if (distance > 0)
        {
            for (double& k : key) k = std::round(k / distance);
        }
        const auto [it, inserted] = seen.emplace(key, label(kept.size()));
        if (inserted) kept.push_back(x);
        newLabel[p] = it->second;
    }
    const label merged = label(s.points.size() - kept.size());
    s.points = std::move(kept);
    for (auto& f : s.triangles)
    {
        for (label& v : f) v = newLabel[v];
    }
    return merged;
}

struct SoupCleanup { label degenerate = 0, duplicate = 0; };

SoupCleanup dropBadTriangles(TriSurface& s)
{
    SoupCleanup c;
    std::map<std::array<label, 3>, int> seen;
    std::vector<std::array<label, 3>> kept;
    for (const auto& f : s.triangles)
    {
        const Vector n = cross(s.points[f[1]] - s.points[f[0]], s.points[f[2]] - s.points[f[0]]);
        const double scale = magSqr(s.points[f[1]] - s.points[f[0]]) + magSqr(s.points[f[2]] - s.points[f[0]]);
        if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2] || !(mag(n) > 1e-12 * scale))
        {
            ++c.degenerate;
            continue;
        }
        std::array<label, 3> key = f;
        std::sort(key.begin(), key.end());
        if (seen[key]++ > 0) { ++c.duplicate; continue; }
        kept.push_back(f);
    }
    s.triangles = std::move(kept);
    return c;
}

//- Edges used by more than two triangles: count and the first one's midpoint.
std::pair<label, Vector> nonManifoldEdges(const TriSurface& s)
{
    std::map<std::pair<label, label>, int> uses;
    for (const auto& f : s.triangles)
    {
        for (int k = 0; k < 3; ++k)
        {
            const label a = f[k], b = f[(k + 1) % 3];
            ++uses[{std::min(a, b), std::max(a, b)}];
        }
    }
    label n = 0;
    Vector where;
    for (const auto& [e, count] : uses)
    {
        if (count > 2)
        {
            if (n == 0) where = 0.5 * (s.points[e.first] + s.points[e.second]);
            ++n;
        }
    }
    return {n, where};
}

struct Hole
{
    Mesh::Halfedge_index halfedge;
    label nEdges = 0;
    Vector centre;
};

std::vector<Hole> findHoles(const Mesh& mesh)
{
    std::vector<Hole> holes;
    std::vector<char> visited(mesh.number_of_halfedges(), 0);
    for (const auto h : mesh.halfedges())
    {
        if (!mesh.is_border(h) || visited[h.idx()]) continue;
        Hole hole{h, 0, {}};
        auto g = h;
        do
        {
            visited[g.idx()] = 1;
            hole.centre += toVector(mesh.point(mesh.target(g)));
            ++hole.nEdges;
            g = mesh.next(g);
        } while (g != h);
        hole.centre /= double(hole.nEdges);
        holes.push_back(hole);
    }
    return holes;
}

TriSurface toTriSurface(Mesh& mesh)
{
    mesh.collect_garbage();
    TriSurface s;
    s.points.reserve(mesh.number_of_vertices());
    for (const auto v : mesh.vertices()) s.points.push_back(toVector(mesh.point(v)));
    for (const auto f : mesh.faces())
    {
        std::array<label, 3> t{};
        int k = 0;
        for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) t[k++] = label(v.idx());
        s.triangles.push_back(t);
    }
    return s;
}

} // namespace

TriSurface repairSurface(const TriSurface& input, const RepairSettings& settings,
                         const std::string& source, std::ostream& log)
{
    const SourceLocation where{source, 0, 0};
    log << "Repairing " << source << ": " << input.points.size() << " points, "
        << input.triangles.size() << " triangles\n";
    TriSurface soup = input;

    const label merged = mergePoints(soup, settings.mergeDistance);
    log << "    merged " << merged << " duplicate points";
    if (settings.mergeDistance > 0) log << " (closer than " << settings.mergeDistance << " m)";
    log << '\n';
    const SoupCleanup cleanup = dropBadTriangles(soup);
    log << "    removed " << cleanup.degenerate << " degenerate and " << cleanup.duplicate
        << " duplicate triangles\n";
    if (soup.triangles.empty()) throw FatalIOError("The surface has no triangles of non-zero area", where);

    const auto [nNonManifold, nonManifoldAt] = nonManifoldEdges(soup);

    std::vector<Point> points;
    points.reserve(soup.points.size());
    for (const Vector& p : soup.points) points.emplace_back(p.x, p.y, p.z);
    std::vector<std::vector<std::size_t>> polygons;
    polygons.reserve(soup.triangles.size());
    for (const auto& f : soup.triangles) polygons.push_back({std::size_t(f[0]), std::size_t(f[1]), std::size_t(f[2])});
    const std::size_t nPointsBefore = points.size();
    const bool orientable = PMP::orient_polygon_soup(points, polygons);
    log << "    oriented the triangles consistently"
        << (orientable ? "" : " (points on non-manifold edges or vertices duplicated)") << '\n';
    if (points.size() != nPointsBefore)
    {
        log << "    duplicated " << points.size() - nPointsBefore << " non-manifold points\n";
    }
    Mesh mesh;
    PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);

    if (settings.keepLargestComponent)
    {
        const std::size_t removed = PMP::keep_largest_connected_components(mesh, 1);
        mesh.collect_garbage();
        log << "    kept the largest connected component, removed " << removed << " other component(s)\n";
    }

    std::vector<Hole> holes = findHoles(mesh);
    label nFilled = 0;
    std::vector<Hole> tooLarge;
    for (const Hole& h : holes)
    {
        if (h.nEdges > settings.maxHoleEdges) { tooLarge.push_back(h); continue; }
        std::vector<Mesh::Face_index> patch;
        std::vector<Mesh::Vertex_index> patchPoints;
        PMP::triangulate_and_refine_hole(mesh, h.halfedge, std::back_inserter(patch), std::back_inserter(patchPoints));
        ++nFilled;
        log << "    filled a hole of " << h.nEdges << " edges at " << str(h.centre) << " with "
            << patch.size() << " triangles\n";
    }
    if (nFilled == 0) log << "    no holes to fill\n";
    if (!tooLarge.empty() || !CGAL::is_closed(mesh) || nNonManifold > 0)
    {
        std::ostringstream os;
        os << "The surface cannot be made watertight and manifold:";
        if (nNonManifold > 0)
        {
            os << "\n    " << nNonManifold << " non-manifold edge(s) (shared by more than two triangles), "
               << "the first at " << str(nonManifoldAt);
        }
        if (!tooLarge.empty())
        {
            const auto largest = std::max_element(tooLarge.begin(), tooLarge.end(),
                [](const Hole& a, const Hole& b) { return a.nEdges < b.nEdges; });
            os << "\n    " << tooLarge.size() << " hole(s) larger than maxHoleEdges " << settings.maxHoleEdges
               << ", the largest with " << largest->nEdges << " edges around " << str(largest->centre);
        }
        if (tooLarge.empty() && nNonManifold == 0)
        {
            os << "\n    " << findHoles(mesh).size() << " hole(s) left after filling";
        }
        throw FatalIOError(os.str(), where, "maxHoleEdges");
    }

    if (!PMP::is_outward_oriented(mesh))
    {
        PMP::reverse_face_orientations(mesh);
        log << "    reversed the orientation (normals now point out of the body)\n";
    }
    else
    {
        log << "    orientation already outward\n";
    }

    if (settings.targetEdgeLength > 0)
    {
        PMP::isotropic_remeshing(faces(mesh), settings.targetEdgeLength, mesh,
                                 PMP::parameters::number_of_iterations(settings.remeshIterations));
        mesh.collect_garbage();
        log << "    remeshed to edge length " << settings.targetEdgeLength << " m: "
            << mesh.number_of_faces() << " triangles\n";
        for (const auto& region : settings.regions)
        {
            std::vector<Mesh::Face_index> inside;
            for (const auto f : mesh.faces())
            {
                Vector c;
                for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) c += toVector(mesh.point(v)) / 3.0;
                if (region.box.contains(c)) inside.push_back(f);
            }
            if (inside.empty())
            {
                log << "    region " << region.name << ": no triangles inside, nothing remeshed\n";
                continue;
            }
            PMP::isotropic_remeshing(inside, region.edgeLength, mesh,
                                     PMP::parameters::number_of_iterations(settings.remeshIterations));
            mesh.collect_garbage();
            log << "    remeshed region " << region.name << " (" << inside.size() << " triangles) to edge length "
                << region.edgeLength << " m: " << mesh.number_of_faces() << " triangles in all\n";
        }
    }

    std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> intersecting;
    PMP::self_intersections(faces(mesh), mesh, std::back_inserter(intersecting));
    if (!intersecting.empty())
    {
        Vector c;
        for (const auto v : CGAL::vertices_around_face(mesh.halfedge(intersecting[0].first), mesh))
        {
            c += toVector(mesh.point(v)) / 3.0;
        }
        throw FatalIOError("The surface intersects itself: " + std::to_string(intersecting.size())
            + " pair(s) of intersecting triangles, the first at " + str(c), where);
    }
    log << "    no self-intersections\n";
    TriSurface result = toTriSurface(mesh);
    log << "    repaired surface: " << result.points.size() << " points, " << result.triangles.size()
        << " triangles, closed, manifold, outward\n";
    return result;
}

} // namespace aqua
