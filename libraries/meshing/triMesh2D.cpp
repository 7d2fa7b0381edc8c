#include "triMesh2D.hpp"

#include "error.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <list>
#include <map>
#include <numbers>

namespace aqua
{

namespace
{

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Delaunay_mesh_vertex_base_2<K>;
using Fb = CGAL::Delaunay_mesh_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<CDT>;
using Point = K::Point_2;

void insertOutline(CDT& cdt, const Outline2& o)
{
    AQUA_CHECK(o.points.size() >= 3, "an outline needs three points");
    std::vector<CDT::Vertex_handle> v;
    for (const Point2& p : o.points) v.push_back(cdt.insert(Point(p.x, p.y)));
    for (std::size_t i = 0; i < v.size(); ++i) cdt.insert_constraint(v[i], v[(i + 1) % v.size()]);
}

//- A point strictly inside a simple polygon (for the hole seeds): the midpoint of the
//  shortest inside chord found along a horizontal line through the centroid's height.
Point2 insidePoint(const Outline2& o)
{
    double yc = 0;
    for (const Point2& p : o.points) yc += p.y / double(o.points.size());
    std::vector<double> xs;
    const std::size_t n = o.points.size();
    for (std::size_t i = 0; i < n; ++i)
    {
        const Point2& a = o.points[i];
        const Point2& b = o.points[(i + 1) % n];
        if ((a.y > yc) != (b.y > yc)) xs.push_back(a.x + (yc - a.y) * (b.x - a.x) / (b.y - a.y));
    }
    AQUA_CHECK(xs.size() >= 2, "a hole outline must enclose an area");
    std::sort(xs.begin(), xs.end());
    return {0.5 * (xs[0] + xs[1]), yc};
}

} // namespace

TriMesh2D triMesh2D(const Outline2& outer, const std::vector<Outline2>& holes, double maxEdge, double minAngleDegrees)
{
    CDT cdt;
    insertOutline(cdt, outer);
    std::list<Point> seeds;
    for (const Outline2& h : holes)
    {
        insertOutline(cdt, h);
        const Point2 s = insidePoint(h);
        seeds.emplace_back(s.x, s.y);
    }
    const double sinA = std::sin(minAngleDegrees * std::numbers::pi / 180);
    CGAL::refine_Delaunay_mesh_2(cdt, seeds.begin(), seeds.end(), Criteria(sinA * sinA, maxEdge), false);

    TriMesh2D mesh;
    std::map<CDT::Vertex_handle, label> index;
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    {
        if (!f->is_in_domain()) continue;
        std::array<label, 3> t{};
        for (int k = 0; k < 3; ++k)
        {
            const auto [it, inserted] = index.emplace(f->vertex(k), label(mesh.points.size()));
            if (inserted) mesh.points.push_back({f->vertex(k)->point().x(), f->vertex(k)->point().y()});
            t[k] = it->second;
        }
        mesh.triangles.push_back(t);
    }
    if (mesh.triangles.empty()) throw FatalError("2D meshing produced no triangles: is every hole inside the outline?");
    return mesh;
}

} // namespace aqua
