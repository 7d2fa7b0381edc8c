// Volume and centroid of a closed, outward-oriented triangulated surface, whole or cut by a
// plane, from the divergence theorem (exact for the piecewise-flat surface).
//
// The part of the solid on the positive side of a plane {x : d(x) = (x - p).n = 0} (n unit)
// is bounded by the surface clipped to d >= 0 and by caps in the plane. The fields
//     F_V = d n                         (div F_V = 1)
//     F_k = (x_k d - n_k d^2 / 2) n     (div F_k = x_k)
// vanish on the plane, so the caps contribute nothing and need not be built: the volume and
// first moments are fluxes through the clipped triangles alone. d is linear over a triangle
// and x_k d quadratic, so the three-edge-midpoint rule integrates both exactly.
#pragma once

#include "triSurface.hpp"

#include <vector>

namespace aqua
{

struct Plane
{
    Vector point;           // m
    Vector normal;          // unit; the kept side is (x - point).normal >= 0
};

//- Volume (m^3) and its first moments (m^4); centre() = moment / volume (m).
struct VolumeIntegrals
{
    double volume = 0;
    Vector moment;

    Vector centre() const { return moment / volume; }
    VolumeIntegrals& operator+=(const VolumeIntegrals& b) { volume += b.volume; moment += b.moment; return *this; }
    VolumeIntegrals& operator-=(const VolumeIntegrals& b) { volume -= b.volume; moment -= b.moment; return *this; }
};

//- The solid enclosed by the whole surface.
VolumeIntegrals volumeIntegrals(const TriSurface& s);

//- The contribution of triangle t clipped to the positive side of `plane` (one term of the
//  sum; summed over the triangles bounding one solid part it gives that part's integrals).
VolumeIntegrals clippedTriangleIntegrals(const TriSurface& s, std::size_t t, const Plane& plane);

//- The solid on the positive side of `plane`, from the triangles listed (all when empty).
VolumeIntegrals clippedVolumeIntegrals(const TriSurface& s, const Plane& plane,
                                       const std::vector<std::size_t>& triangles = {});

} // namespace aqua
