// A triangulated surface: points (m) and triangles of point labels, the form every step of
// the geometry chain hands on (scans after reading, repaired bodies, the mannequin).
// Triangles are counter-clockwise seen from outside for a closed, outward-oriented surface.
#pragma once

#include "token.hpp"
#include "vector.hpp"

#include <array>
#include <string>
#include <vector>

namespace aqua
{

struct TriSurface
{
    std::vector<Vector> points;                     // #P points, m
    std::vector<std::array<label, 3>> triangles;    // #T triangles, point labels
};

//- Axis-aligned bounding box (m).
struct BoundBox
{
    Vector min{1e300, 1e300, 1e300};
    Vector max{-1e300, -1e300, -1e300};

    void add(const Vector& p);
    Vector centre() const { return 0.5 * (min + max); }
    Vector span() const { return max - min; }
    bool contains(const Vector& p) const;
};

BoundBox boundBox(const TriSurface& s);

//- Area of triangle t (m^2).
double triangleArea(const TriSurface& s, std::size_t t);

//- Total area (m^2).
double surfaceArea(const TriSurface& s);

//- Topology of a triangulated surface, from its edges.
struct SurfaceTopology
{
    label nBoundaryEdges = 0;       // edges used by one triangle (hole rims)
    label nNonManifoldEdges = 0;    // edges used by three or more triangles
    label nMisorientedEdges = 0;    // edges used twice in the same direction
    label nHoles = 0;               // closed loops of boundary edges
    label nComponents = 0;          // edge-connected components
    Vector firstDefect;             // m, midpoint of the first bad edge found (if any)

    //- Every edge shared by exactly two triangles, in opposite directions.
    bool closedManifoldOriented() const
    {
        return nBoundaryEdges == 0 && nNonManifoldEdges == 0 && nMisorientedEdges == 0;
    }
};

SurfaceTopology surfaceTopology(const TriSurface& s);

//- Multiply every point by `factor` (length unit conversion).
void scaleSurface(TriSurface& s, double factor);

} // namespace aqua
