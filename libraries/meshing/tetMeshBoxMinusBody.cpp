#include "tetMeshBoxMinusBody.hpp"

#include "error.hpp"
#include "progress.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polyhedral_complex_mesh_domain_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/make_mesh_3.h>
#include <CGAL/refine_mesh_3.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <ostream>
#include <queue>
#include <set>

namespace aqua
{

namespace
{

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using FaceGraph = CGAL::Surface_mesh<Point>;
using Domain = CGAL::Polyhedral_complex_mesh_domain_3<K, FaceGraph>;
using Tr = CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
using C3t3 = CGAL::Mesh_complex_3_in_triangulation_3<Tr, Domain::Corner_index, Domain::Curve_index>;
using Criteria = CGAL::Mesh_criteria_3<Tr>;
using Triangles = std::vector<K::Triangle_3>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>>>;

double boxDistance(const BoundBox& b, const Vector& x)
{
    double d2 = 0;
    for (int k = 0; k < 3; ++k)
    {
        const double e = std::max({b.min[k] - x[k], x[k] - b.max[k], 0.0});
        d2 += e * e;
    }
    return std::sqrt(d2);
}

struct SizeField
{
    const TetMeshSettings* settings;
    const Tree* tree;
    const Triangles* triangles;
    const std::vector<double>* surfaceSize;     // m, per body triangle
    using FT = K::FT;
    using Index = Domain::Index;
    FT operator()(const Point& p, const int, const Index&) const
    {
        const auto [q, id] = tree->closest_point_and_primitive(p);
        const double d = std::sqrt(CGAL::squared_distance(p, q));
        const double hs = (*surfaceSize)[std::size_t(id - triangles->begin())];
        return tetMeshSize(*settings, Vector{p.x(), p.y(), p.z()}, d, hs);
    }
};

//- h_s of the header per body triangle: thickness by ray casting, then graded over the
//  surface from the thinnest parts (Dijkstra on the triangles' edge adjacency).
std::vector<double> surfaceSizes(const TriSurface& body, const Tree& tree, const Triangles& triangles,
                                 const TetMeshSettings& s)
{
    const std::size_t n = body.triangles.size();
    std::vector<double> h(n, s.bodySize);
    std::vector<Vector> centre(n);
    for (std::size_t t = 0; t < n; ++t)
    {
        const auto& f = body.triangles[t];
        const Vector a = body.points[f[0]], b = body.points[f[1]], c = body.points[f[2]];
        centre[t] = (a + b + c) / 3.0;
        const Vector nrm = cross(b - a, c - a);
        if (!(mag(nrm) > 0)) continue;
        const Vector inward = -nrm / mag(nrm);
        const Point o(centre[t].x, centre[t].y, centre[t].z);
        const K::Ray_3 ray(o, K::Vector_3(inward.x, inward.y, inward.z));
        const auto self = triangles.begin() + std::ptrdiff_t(t);
        const auto hit = tree.first_intersected_primitive(ray, [&](Triangles::const_iterator id) { return id == self; });
        if (!hit) continue;
        const double thickness = std::sqrt(CGAL::squared_distance(o, **hit));
        if (thickness > 0) h[t] = std::min(h[t], thickness / s.thicknessCells);
    }
    std::map<std::pair<label, label>, std::vector<std::size_t>> edgeFaces;
    for (std::size_t t = 0; t < n; ++t)
    {
        const auto& f = body.triangles[t];
        for (int k = 0; k < 3; ++k)
        {
            edgeFaces[{std::min(f[k], f[(k + 1) % 3]), std::max(f[k], f[(k + 1) % 3])}].push_back(t);
        }
    }
    std::vector<std::vector<std::size_t>> neighbours(n);
    for (const auto& [e, faces] : edgeFaces)
    {
        for (std::size_t i : faces)
        {
            for (std::size_t j : faces) if (i != j) neighbours[i].push_back(j);
        }
    }
    using Item = std::pair<double, std::size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    for (std::size_t t = 0; t < n; ++t) queue.push({h[t], t});
    while (!queue.empty())
    {
        const auto [ht, t] = queue.top();
        queue.pop();
        if (ht > h[t]) continue;
        for (std::size_t u : neighbours[t])
        {
            const double hu = ht + s.gradation * mag(centre[u] - centre[t]);
            if (hu < h[u]) { h[u] = hu; queue.push({hu, u}); }
        }
    }
    return h;
}

FaceGraph toFaceGraph(const TriSurface& s)
{
    FaceGraph g;
    std::vector<FaceGraph::Vertex_index> v;
    v.reserve(s.points.size());
    for (const Vector& p : s.points) v.push_back(g.add_vertex(Point(p.x, p.y, p.z)));
    for (const auto& t : s.triangles)
    {
        const auto f = g.add_face(v[t[0]], v[t[1]], v[t[2]]);
        AQUA_CHECK(f != FaceGraph::null_face(), "the body surface must be manifold (repairSurface)");
    }
    return g;
}

//- The six sides of the box, two outward triangles each.
FaceGraph boxFaceGraph(const BoundBox& b)
{
    FaceGraph g;
    std::array<FaceGraph::Vertex_index, 8> v;
    for (int i = 0; i < 8; ++i)
    {
        v[i] = g.add_vertex(Point((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z));
    }
    // Quads counter-clockwise seen from outside.
    const int quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
    for (const auto& q : quads)
    {
        g.add_face(v[q[0]], v[q[1]], v[q[2]]);
        g.add_face(v[q[0]], v[q[2]], v[q[3]]);
    }
    return g;
}

Triangles cgalTriangles(const TriSurface& surface)
{
    Triangles triangles;
    triangles.reserve(surface.triangles.size());
    for (const auto& t : surface.triangles)
    {
        const Vector& a = surface.points[t[0]];
        const Vector& b = surface.points[t[1]];
        const Vector& c = surface.points[t[2]];
        triangles.emplace_back(Point(a.x, a.y, a.z), Point(b.x, b.y, b.z), Point(c.x, c.y, c.z));
    }
    return triangles;
}

//- Whether a point lies on the box's sides or on the body (within boundaryTolerance).
struct OnBoundary
{
    const BoundBox& box;
    const Tree& tree;
    double tol;     // m
    bool onBox(const Point& p) const
    {
        bool inside = true, onSide = false;
        for (int k = 0; k < 3; ++k)
        {
            inside = inside && p[k] > box.min[k] - tol && p[k] < box.max[k] + tol;
            onSide = onSide || std::abs(p[k] - box.min[k]) < tol || std::abs(p[k] - box.max[k]) < tol;
        }
        return inside && onSide;
    }
    bool onBody(const Point& p) const { return tree.squared_distance(p) < tol * tol; }
};

//- Vertices of the fluid's boundary facets (between a cell of subdomain 1 and one that is
//  not) that lie on neither the box nor the body.
std::vector<Tr::Vertex_handle> verticesOffTheBoundary(const C3t3& c3t3, const OnBoundary& on)
{
    const Tr& tr = c3t3.triangulation();
    std::set<Tr::Vertex_handle> off;
    for (auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c)
    {
        if (c3t3.subdomain_index(c) != 1) continue;
        for (int k = 0; k < 4; ++k)
        {
            const auto n = c->neighbor(k);
            if (!tr.is_infinite(n) && c3t3.subdomain_index(n) == 1) continue;
            for (int i = 1; i < 4; ++i)
            {
                const auto v = c->vertex((k + i) % 4);
                const Point p = tr.point(v).point();
                if (!on.onBox(p) && !on.onBody(p)) off.insert(v);
            }
        }
    }
    return {off.begin(), off.end()};
}

//- The global optimisers (ODT, Lloyd) move vertices and rebuild the restricted Delaunay
//  complex; an interior vertex that ends up on a restricted facet is projected onto the
//  surface along a fitted plane, and when that fails it is still marked a surface vertex
//  (CGAL 5.5 C3T3_helpers::rebuild_restricted_delaunay). Its facets then bound the fluid
//  away from every surface: a pocket in the box wall, whose faces the polyMesh conversion
//  could only give to the body. Such vertices are removed from the triangulation (those of
//  the protected features, the box's edges, are made interior instead) and Delaunay
//  refinement resumes with the facet topology criterion alone (no sizes, which the optimised
//  mesh need not meet everywhere), in the triangulation as it is (the protecting balls'
//  weights kept): facets without all their vertices on the surface are split at their
//  surface centres. `rounds` 0 only checks (after exudation, whose weights refinement must
//  not inherit). A FatalError if such vertices remain.
void restoreBoundary(C3t3& c3t3, const Domain& domain, const OnBoundary& on, const std::string& stage, int rounds,
                     std::ostream& log)
{
    namespace P = CGAL::parameters;
    const Criteria criteria(P::facet_topology = CGAL::FACET_VERTICES_ON_SURFACE);
    for (int round = 0; round < rounds; ++round)
    {
        const std::vector<Tr::Vertex_handle> off = verticesOffTheBoundary(c3t3, on);
        if (off.empty()) return;
        const Point p = c3t3.triangulation().point(off.front()).point();
        log << "    " << stage << " left " << off.size() << " point(s) of the fluid's boundary on neither the box nor the body"
            << " (first at (" << p.x() << ' ' << p.y() << ' ' << p.z() << ") m): refining again\n";
        // Removed from the triangulation: kept as interior points a fraction of a cell from
        // the surface, the refinement would split the surface around each until no surface
        // facet's ball holds it, leaving a cluster of tiny cells there (measured: the sphere of
        // tutorials/validation/sphereGalilean, a point 0.9 mm off the surface with 16.7 mm
        // cells gave facets of 0.8 mm and cells 1/4,600 of their neighbours' volume, whose
        // Courant number diverged). Points of the protected features (box edges) stay, as
        // interior points. refine_mesh_3 clears and rebuilds the complex's cells and facets
        // from the triangulation before it refines, so the cells the removals make are given
        // their subdomains there.
        // Thousands of such points: ODT stopped by optimisationTime in its first iterations (25,000
        // to 51,000 of a 1M-cell mesh's with 10 s). Neither repair makes a usable mesh of that
        // (measured, removed: non-orthogonality 88-93 degrees; made interior and refined around:
        // 88 degrees and cells 1/3,600 of their neighbours' thickness): say so.
        if (off.size() > std::max<std::size_t>(100, c3t3.triangulation().number_of_vertices() / 1000))
        {
            log << "Warning: " << stage << " left " << off.size() << " of the " << c3t3.triangulation().number_of_vertices()
                << " points off the boundary: an optimisationTime too short for this mesh stops it before its first\n"
                   "    iterations end, and the mesh will have badly shaped cells at the body; raise optimisationTime or set it to 0\n";
        }
        std::size_t removed = 0;
        for (const auto& v : off)
        {
            if (c3t3.in_dimension(v) == 2 || c3t3.in_dimension(v) == 3)
            {
                c3t3.triangulation().remove(v);
                ++removed;
            }
            else
            {
                c3t3.set_dimension(v, 3);
                c3t3.set_index(v, domain.index_from_subdomain_index(1));
            }
        }
        const std::size_t before = c3t3.triangulation().number_of_vertices();
        CGAL::refine_mesh_3(c3t3, domain, criteria, P::no_perturb(), P::no_exude(), P::manifold(), P::no_reset_c3t3());
        log << "    removed " << removed << " of them; refinement added " << c3t3.triangulation().number_of_vertices() - before
            << " point(s)\n";
    }
    const std::vector<Tr::Vertex_handle> off = verticesOffTheBoundary(c3t3, on);
    if (!off.empty())
    {
        const Point p = c3t3.triangulation().point(off.front()).point();
        throw FatalError("Volume meshing: after " + stage + ", " + std::to_string(off.size()) + " point(s) of the fluid's boundary "
            "lie on neither the domain box nor the body (first at (" + std::to_string(p.x()) + ' ' + std::to_string(p.y()) + ' '
            + std::to_string(p.z()) + ") m); try another bodySize or optimisation");
    }
}

} // namespace

double boundaryTolerance(const BoundBox& domain)
{
    return 1e-6 * mag(domain.span());
}

double tetMeshSize(const TetMeshSettings& s, const Vector& x, double distanceToBody, double surfaceSize)
{
    double h = std::min(s.farSize, surfaceSize + s.gradation * distanceToBody);
    for (const SizingBox& r : s.refinements) h = std::min(h, r.size + s.gradation * boxDistance(r.box, x));
    return h;
}

struct SurfaceProjection::Impl
{
    Triangles triangles;
    Tree tree;
};

SurfaceProjection::SurfaceProjection(const TriSurface& surface) : impl_(std::make_unique<Impl>())
{
    impl_->triangles = cgalTriangles(surface);
    impl_->tree.insert(impl_->triangles.begin(), impl_->triangles.end());
    impl_->tree.accelerate_distance_queries();
}

SurfaceProjection::~SurfaceProjection() = default;

Vector SurfaceProjection::nearest(const Vector& x) const
{
    const Point p = impl_->tree.closest_point(Point(x.x, x.y, x.z));
    return {p.x(), p.y(), p.z()};
}

TetMesh tetMeshBoxMinusBody(const TriSurface& body, const TetMeshSettings& settings, std::ostream& log)
{
    Progress progress(log, "Volume meshing", 0.0);
    const Triangles triangles = cgalTriangles(body);
    Tree tree(triangles.begin(), triangles.end());
    tree.accelerate_distance_queries();

    // Subdomain 1 is the fluid; 0 the outside of the box and the inside of the body. The
    // first index of a pair is the subdomain on the side the outward normals point away from
    // (CGAL's "positive side" of a counter-clockwise triangle).
    std::vector<FaceGraph> patches{boxFaceGraph(settings.domain), toFaceGraph(body)};
    const std::pair<int, int> incident[] = {{1, 0}, {0, 1}};
    Domain domain(patches.begin(), patches.end(), incident, incident + 2);
    domain.detect_features(settings.featureAngle);

    const std::vector<double> hs = surfaceSizes(body, tree, triangles, settings);
    log << "    body cell size " << *std::min_element(hs.begin(), hs.end()) << " to " << *std::max_element(hs.begin(), hs.end())
        << " m (thin parts: " << settings.thicknessCells << " cells across)\n";
    const SizeField size{&settings, &tree, &triangles, &hs};
    const double distance = settings.facetDistance > 0 ? settings.facetDistance : settings.bodySize / 10;
    namespace P = CGAL::parameters;
    const Criteria criteria(P::edge_size = size, P::facet_angle = settings.facetAngle, P::facet_size = size,
                            P::facet_distance = distance, P::cell_radius_edge_ratio = settings.cellRadiusEdgeRatio,
                            P::cell_size = size);
    progress.report(0.05, "refining");
    C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, P::no_perturb(), P::no_exude(), P::manifold());
    log << "    Delaunay refinement: " << c3t3.number_of_cells_in_complex() << " tetrahedra\n";
    const OnBoundary on{settings.domain, tree, boundaryTolerance(settings.domain)};
    const double tl = settings.optimisationTime;
    if (settings.odt)
    {
        progress.report(0.5, "ODT smoothing");
        CGAL::odt_optimize_mesh_3(c3t3, domain, P::time_limit = tl);
        restoreBoundary(c3t3, domain, on, "ODT smoothing", 3, log);
    }
    if (settings.lloyd)
    {
        progress.report(0.6, "Lloyd smoothing");
        CGAL::lloyd_optimize_mesh_3(c3t3, domain, P::time_limit = tl);
        restoreBoundary(c3t3, domain, on, "Lloyd smoothing", 3, log);
    }
    if (settings.perturb)
    {
        progress.report(0.7, "sliver perturbation");
        CGAL::perturb_mesh_3(c3t3, domain, P::time_limit = tl, P::sliver_bound = settings.sliverBound);
        restoreBoundary(c3t3, domain, on, "sliver perturbation", 3, log);
    }
    if (settings.exude)
    {
        progress.report(0.85, "sliver exudation");
        CGAL::exude_mesh_3(c3t3, P::time_limit = tl, P::sliver_bound = settings.sliverBound);
        restoreBoundary(c3t3, domain, on, "sliver exudation", 0, log);
    }

    TetMesh mesh;
    std::map<Tr::Vertex_handle, label> index;
    const auto& tr = c3t3.triangulation();
    auto cp = tr.geom_traits().construct_point_3_object();
    for (auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c)
    {
        if (c3t3.subdomain_index(c) != 1) continue;
        std::array<label, 4> tet{};
        for (int k = 0; k < 4; ++k)
        {
            const auto v = c->vertex(k);
            const auto [it, inserted] = index.emplace(v, label(mesh.points.size()));
            if (inserted)
            {
                const Point p = cp(tr.point(v));
                mesh.points.push_back({p.x(), p.y(), p.z()});
                mesh.onBody.push_back(on.onBody(p));
            }
            tet[k] = it->second;
        }
        mesh.tets.push_back(tet);
    }
    progress.report(1.0, std::to_string(mesh.tets.size()) + " tetrahedra, " + std::to_string(mesh.points.size()) + " points");
    if (mesh.tets.empty())
    {
        throw FatalError("Volume meshing produced no tetrahedra in the fluid region: is the body inside the domain box?");
    }
    return mesh;
}

} // namespace aqua
