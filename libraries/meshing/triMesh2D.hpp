// Triangles of a planar domain with holes by CGAL's 2D constrained Delaunay triangulation and
// Delaunay refinement (Delaunay_mesher_2, Shewchuk's algorithm): angles at least `minAngle`
// (CGAL's bound B = sin^2 minAngle), edges at most `maxEdge`. Outlines are given
// already split into their boundary edges, so the mesh grades from a finely split outline
// (a cylinder) to the coarse interior by the angle bound alone.
#pragma once

#include "token.hpp"

#include <array>
#include <vector>

namespace aqua
{

struct Point2 { double x = 0, y = 0; };

//- A closed polygon; edge i joins points i and i+1 (mod n) and belongs to edgePatches[i].
struct Outline2
{
    std::vector<Point2> points;     // m
    std::vector<label> edgePatches;
};

struct TriMesh2D
{
    std::vector<Point2> points;                 // m
    std::vector<std::array<label, 3>> triangles;    // counter-clockwise
};

//- The domain inside `outer` and outside every hole. Points of the outlines are kept.
TriMesh2D triMesh2D(const Outline2& outer, const std::vector<Outline2>& holes, double maxEdge,
                    double minAngleDegrees = 25);

} // namespace aqua
