#include "massProperties.hpp"

#include <limits>

namespace aqua
{

namespace
{

//- Flux of F_V and F_k through the flat triangle (a, b, c) (d measured from `plane`).
VolumeIntegrals triangleFlux(const Vector& a, const Vector& b, const Vector& c, const Plane& plane)
{
    const Vector S = 0.5 * cross(b - a, c - a);     // area vector, m^2
    const double nS = dot(plane.normal, S);
    VolumeIntegrals r;
    const Vector mids[3] = {0.5 * (a + b), 0.5 * (b + c), 0.5 * (c + a)};
    double dMean = 0;
    Vector fMean;
    for (const Vector& m : mids)
    {
        const double d = dot(m - plane.point, plane.normal);
        dMean += d / 3;
        fMean += (d / 3) * m - (d * d / 6) * plane.normal;
    }
    r.volume = nS * dMean;
    r.moment = nS * fMean;
    return r;
}

} // namespace

VolumeIntegrals clippedTriangleIntegrals(const TriSurface& s, std::size_t t, const Plane& plane)
{
    const auto& f = s.triangles[t];
    Vector p[3];
    double d[3];
    int nIn = 0;
    for (int k = 0; k < 3; ++k)
    {
        p[k] = s.points[f[k]];
        d[k] = dot(p[k] - plane.point, plane.normal);
        if (d[k] >= 0) ++nIn;
    }
    if (nIn == 3) return triangleFlux(p[0], p[1], p[2], plane);
    if (nIn == 0) return {};
    // Sutherland-Hodgman against one plane: a triangle or a quadrilateral, kept in order.
    Vector poly[4];
    int n = 0;
    for (int k = 0; k < 3; ++k)
    {
        const int j = (k + 1) % 3;
        if (d[k] >= 0) poly[n++] = p[k];
        if ((d[k] >= 0) != (d[j] >= 0))
        {
            const double w = d[k] / (d[k] - d[j]);
            poly[n++] = p[k] + w * (p[j] - p[k]);
        }
    }
    VolumeIntegrals r = triangleFlux(poly[0], poly[1], poly[2], plane);
    if (n == 4) r += triangleFlux(poly[0], poly[2], poly[3], plane);
    return r;
}

VolumeIntegrals clippedVolumeIntegrals(const TriSurface& s, const Plane& plane,
                                       const std::vector<std::size_t>& triangles)
{
    VolumeIntegrals r;
    if (triangles.empty())
    {
        for (std::size_t t = 0; t < s.triangles.size(); ++t) r += clippedTriangleIntegrals(s, t, plane);
    }
    else
    {
        for (std::size_t t : triangles) r += clippedTriangleIntegrals(s, t, plane);
    }
    return r;
}

VolumeIntegrals volumeIntegrals(const TriSurface& s)
{
    // A plane below the whole surface: nothing is clipped, and d stays of the body's size.
    const BoundBox b = boundBox(s);
    return clippedVolumeIntegrals(s, Plane{b.min - Vector{1e-3, 0, 0}, Vector{1, 0, 0}});
}

} // namespace aqua
