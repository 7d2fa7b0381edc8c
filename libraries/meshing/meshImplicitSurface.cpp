#include "meshImplicitSurface.hpp"

#include "error.hpp"
#include "massProperties.hpp"

#include <CGAL/Complex_2_in_triangulation_3.h>
#include <CGAL/Random.h>
#include <CGAL/Implicit_surface_3.h>
#include <CGAL/IO/facets_in_complex_2_to_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_default_triangulation_3.h>
#include <CGAL/make_surface_mesh.h>

#include <cmath>

namespace aqua
{

namespace
{

using Tr = CGAL::Surface_mesh_default_triangulation_3;
using C2t3 = CGAL::Complex_2_in_triangulation_3<Tr>;
using GT = Tr::Geom_traits;
using Point = GT::Point_3;

struct Function
{
    const ImplicitSurface* s;
    GT::FT operator()(const Point& p) const { return s->f(Vector{p.x(), p.y(), p.z()}); }
};

} // namespace

TriSurface meshImplicitSurface(const ImplicitSurface& surface, double radius, double distance)
{
    AQUA_CHECK(surface.f(surface.inside) < 0, "the implicit surface's inside point is not inside");
    // The mesher's initial points come from CGAL's default generator, seeded from the clock:
    // seed it, so that the same subject always gives the same surface.
    CGAL::get_default_random() = CGAL::Random(0);
    Tr tr;
    C2t3 c2t3(tr);
    const Point c(surface.inside.x, surface.inside.y, surface.inside.z);
    CGAL::Implicit_surface_3<GT, Function> implicit(Function{&surface},
        GT::Sphere_3(c, surface.boundingRadius * surface.boundingRadius), 1e-6);
    CGAL::Surface_mesh_default_criteria_3<Tr> criteria(30.0, radius, distance);
    CGAL::make_surface_mesh(c2t3, implicit, criteria, CGAL::Manifold_tag());

    CGAL::Surface_mesh<Point> mesh;
    CGAL::facets_in_complex_2_to_triangle_mesh(c2t3, mesh);
    TriSurface s;
    for (const auto v : mesh.vertices())
    {
        const Point& p = mesh.point(v);
        s.points.push_back({p.x(), p.y(), p.z()});
    }
    for (const auto f : mesh.faces())
    {
        std::array<label, 3> t{};
        int k = 0;
        for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) t[k++] = label(v.idx());
        s.triangles.push_back(t);
    }
    if (s.triangles.empty()) throw FatalError("Surface meshing of the implicit surface produced no triangles");
    if (volumeIntegrals(s).volume < 0)
    {
        for (auto& t : s.triangles) std::swap(t[1], t[2]);
    }
    return s;
}

TriSurface meshImplicitSurface(const ImplicitSurface& surface, label nTriangles)
{
    AQUA_CHECK(nTriangles > 0, "a positive number of triangles");
    // Coarse pass for the area; an equilateral triangle of circumradius r has area
    // (3 sqrt(3) / 4) r^2, and restricted Delaunay facets come out somewhat below the bound.
    const double r0 = surface.boundingRadius / 30;
    const TriSurface coarse = meshImplicitSurface(surface, r0, r0 / 10);
    const double area = surfaceArea(coarse);
    const double r = 1.25 * std::sqrt(area / double(nTriangles) / (3 * std::sqrt(3.0) / 4));
    return meshImplicitSurface(surface, r, r / 10);
}

} // namespace aqua
