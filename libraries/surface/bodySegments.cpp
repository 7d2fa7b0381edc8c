#include "bodySegments.hpp"

#include "atomicWrite.hpp"
#include "dictionaryIO.hpp"
#include "error.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <ostream>
#include <sstream>

namespace aqua
{

namespace
{

Vector toVector(const Vector3d& v) { return {v.x(), v.y(), v.z()}; }

Vector unit(const Vector& v, const std::string& what)
{
    const double m = mag(v);
    if (!(m > 1e-9)) throw FatalError("The skeleton has coincident " + what + " centres");
    return v / m;
}

JointPlane bisectorPlane(const std::string& name, const Vector& proximal, const Vector& centre,
                         const Vector& distal, const std::string& what)
{
    const Vector a = unit(centre - proximal, what);
    const Vector b = unit(distal - centre, what);
    Vector n = a + b;
    if (mag(n) < 1e-6) n = b;      // a bone folded back onto its parent: the distal bone decides
    return {name, Plane{centre, n / mag(n)}};
}

double signedDistance(const Plane& p, const Vector& x) { return dot(x - p.point, p.normal); }

} // namespace

SegmentChain segmentChain(const Skeleton& s)
{
    const Vector ij = toVector(s.thoraxOrigin), gh = toVector(s.shoulder), el = toVector(s.elbow),
                 wr = toVector(s.wrist), tip = toVector(s.handEnd);
    SegmentChain c;
    // the trunk's direction from the shoulder: IJ's, lowered with a lowered arm (skeleton.hpp)
    c.joints[0] = bisectorPlane("shoulder", toVector(shoulderProximalReference(s)), gh, el, "thorax origin, shoulder and elbow");
    c.joints[1] = bisectorPlane("elbow", gh, el, wr, "shoulder, elbow and wrist");
    c.joints[2] = bisectorPlane("wrist", el, wr, tip, "elbow, wrist and hand-end");
    c.distalTip = tip;
    c.proximalReference = ij;
    return c;
}

BodySegments::BodySegments(const TriSurface& surface, const SegmentChain& chain)
:
    surface_(surface),
    chain_(chain)
{
    const std::size_t nT = surface.triangles.size();
    AQUA_CHECK(nT > 0, "an empty surface");
    centres_.resize(nT);
    for (std::size_t t = 0; t < nT; ++t)
    {
        const auto& f = surface.triangles[t];
        centres_[t] = (surface.points[f[0]] + surface.points[f[1]] + surface.points[f[2]]) / 3.0;
    }

    // Grid of triangle centres, about three triangles across a cell, at most 2e6 cells.
    box_ = boundBox(surface);
    const Vector span = box_.span();
    cell_ = std::max(3 * std::sqrt(surfaceArea(surface) / double(nT)), 1e-9);
    while ((span.x / cell_ + 1) * (span.y / cell_ + 1) * (span.z / cell_ + 1) > 2e6) cell_ *= 1.5;
    for (int k = 0; k < 3; ++k) n_[k] = long(span[k] / cell_) + 1;
    grid_.resize(std::size_t(n_[0] * n_[1] * n_[2]));
    for (std::size_t t = 0; t < nT; ++t)
    {
        long ijk[3];
        for (int k = 0; k < 3; ++k)
        {
            ijk[k] = std::clamp(long((centres_[t][k] - box_.min[k]) / cell_), 0L, n_[k] - 1);
        }
        grid_[std::size_t((ijk[2] * n_[1] + ijk[1]) * n_[0] + ijk[0])].push_back(t);
    }

    // Edge -> triangles, for the floods.
    std::map<std::pair<label, label>, std::vector<std::size_t>> edgeFaces;
    for (std::size_t t = 0; t < nT; ++t)
    {
        const auto& f = surface.triangles[t];
        for (int k = 0; k < 3; ++k)
        {
            const label a = f[k], b = f[(k + 1) % 3];
            edgeFaces[{std::min(a, b), std::max(a, b)}].push_back(t);
        }
    }

    body_ = volumeIntegrals(surface);
    const std::size_t seed = nearestTriangle(chain.distalTip);
    const std::size_t trunk = nearestTriangle(chain.proximalReference);
    std::array<VolumeIntegrals, 3> distalIntegrals;
    for (int j = 0; j < 3; ++j)
    {
        const Plane& plane = chain.joints[j].plane;
        auto positive = [&](label p) { return signedDistance(plane, surface.points[p]) >= 0; };
        std::vector<char> in(nT, 0);
        std::vector<std::size_t> stack;
        std::vector<std::size_t> members;
        const auto& fs = surface.triangles[seed];
        if (!(positive(fs[0]) || positive(fs[1]) || positive(fs[2])))
        {
            throw FatalError("The tip of the hand (" + std::to_string(chain.distalTip.x) + " "
                + std::to_string(chain.distalTip.y) + " " + std::to_string(chain.distalTip.z)
                + ") is not distal to the plane of the " + chain.joints[j].name
                + ": the skeleton does not fit the surface");
        }
        in[seed] = 1;
        stack.push_back(seed);
        while (!stack.empty())
        {
            const std::size_t t = stack.back();
            stack.pop_back();
            members.push_back(t);
            const auto& f = surface.triangles[t];
            for (int k = 0; k < 3; ++k)
            {
                const label a = f[k], b = f[(k + 1) % 3];
                if (!(positive(a) || positive(b))) continue;
                for (std::size_t u : edgeFaces[{std::min(a, b), std::max(a, b)}])
                {
                    if (!in[u]) { in[u] = 1; stack.push_back(u); }
                }
            }
        }
        if (in[trunk])
        {
            throw FatalError("The part of the body distal to the " + chain.joints[j].name
                + "'s plane reaches the thorax origin: the plane does not separate the limb from "
                  "the trunk (is the arm touching the trunk in the rest pose?)");
        }
        for (std::size_t t : members) distalIntegrals[j] += clippedTriangleIntegrals(surface, t, plane);
        // One ring more for classifying points near the plane (their nearest triangle may
        // lie just on the proximal side).
        std::vector<char> ring = in;
        for (std::size_t t : members)
        {
            const auto& f = surface.triangles[t];
            for (int k = 0; k < 3; ++k)
            {
                const label a = f[k], b = f[(k + 1) % 3];
                for (std::size_t u : edgeFaces[{std::min(a, b), std::max(a, b)}]) ring[u] = 1;
            }
        }
        distal_[j] = std::move(ring);
    }
    segments_[0] = body_;
    segments_[0] -= distalIntegrals[0];
    for (int j = 0; j < 3; ++j)
    {
        segments_[j + 1] = distalIntegrals[j];
        if (j < 2) segments_[j + 1] -= distalIntegrals[j + 1];
    }
}

std::size_t BodySegments::nearestTriangle(const Vector& x) const
{
    long c[3];
    for (int k = 0; k < 3; ++k) c[k] = std::clamp(long((x[k] - box_.min[k]) / cell_), 0L, n_[k] - 1);
    // Distance from x to the box of cells searched so far (x may lie outside the grid).
    double outside = 0;
    for (int k = 0; k < 3; ++k)
    {
        const double lo = box_.min[k] - x[k], hi = x[k] - (box_.min[k] + double(n_[k]) * cell_);
        outside += std::pow(std::max({lo, hi, 0.0}), 2);
    }
    outside = std::sqrt(outside);
    std::size_t best = 0;
    double bestD2 = 1e300;
    const long maxRing = std::max({n_[0], n_[1], n_[2]});
    for (long r = 0; r <= maxRing; ++r)
    {
        for (long i = c[0] - r; i <= c[0] + r; ++i)
        for (long j = c[1] - r; j <= c[1] + r; ++j)
        for (long k = c[2] - r; k <= c[2] + r; ++k)
        {
            if (std::max({std::abs(i - c[0]), std::abs(j - c[1]), std::abs(k - c[2])}) != r) continue;
            if (i < 0 || j < 0 || k < 0 || i >= n_[0] || j >= n_[1] || k >= n_[2]) continue;
            for (std::size_t t : grid_[std::size_t((k * n_[1] + j) * n_[0] + i)])
            {
                const double d2 = magSqr(centres_[t] - x);
                if (d2 < bestD2) { bestD2 = d2; best = t; }
            }
        }
        // Every centre not yet searched is at least r cells away from x's cell.
        if (bestD2 < 1e300 && std::sqrt(bestD2) <= outside + double(r) * cell_) break;
    }
    return best;
}

int BodySegments::segmentOf(const Vector& x) const
{
    const std::size_t t = nearestTriangle(x);
    int segment = 0;
    for (int j = 0; j < 3; ++j)
    {
        if (!distal_[j][t] || signedDistance(chain_.joints[j].plane, x) < 0) break;
        segment = j + 1;
    }
    return segment;
}

std::vector<int> BodySegments::triangleSegments() const
{
    std::vector<int> s(centres_.size());
    for (std::size_t t = 0; t < centres_.size(); ++t) s[t] = segmentOf(centres_[t]);
    return s;
}

void writeSegmentVolumes(const std::filesystem::path& file, const BodySegments& segments)
{
    std::ostringstream os;
    FoamFileHeader header;
    header.className = "dictionary";
    header.object = "segmentVolumes";
    header.location = "constant";
    writeFoamHeader(os, header, WriteOptions{});
    os << "// Volume and centre of buoyancy (m, ICS, rest pose) of each segment of the closed body\n"
          "// surface cut at the joints' planes (libraries/surface/bodySegments.hpp).\n\n"
       << std::setprecision(10);
    auto entry = [&](const std::string& name, const VolumeIntegrals& v)
    {
        const Vector c = v.centre();
        os << std::left << std::setw(9) << name << "{ volume [0 3 0 0 0 0 0] " << v.volume
           << "; centreOfBuoyancy (" << c.x << ' ' << c.y << ' ' << c.z << "); }\n";
    };
    for (int s = 0; s < nSegments; ++s) entry(segmentName(allSegments[s]), segments.segments()[s]);
    entry("body", segments.body());
    writeFoamFooter(os);
    writeFileAtomically(file, os.str());
}

} // namespace aqua
