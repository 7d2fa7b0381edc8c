// A closed, manifold triangulation of an implicit surface f(x) = 0 (f < 0 inside) with
// CGAL's Surface_mesher (Boissonnat & Oudot 2005, restricted Delaunay refinement):
// facets no flatter than 30 degrees, Delaunay ball radius at most `radius` and centre-to-
// surface distance at most `distance`. The result is oriented outward.
#pragma once

#include "triSurface.hpp"

#include <functional>

namespace aqua
{

struct ImplicitSurface
{
    std::function<double(const Vector&)> f;     // m, negative inside
    Vector inside;                              // m, a point with f < 0
    double boundingRadius = 1;                  // m, a sphere about `inside` holding the surface
};

TriSurface meshImplicitSurface(const ImplicitSurface& surface, double radius, double distance);

//- The same with `radius` chosen for about `nTriangles` triangles (a coarse pass measures
//  the area first).
TriSurface meshImplicitSurface(const ImplicitSurface& surface, label nTriangles);

} // namespace aqua
