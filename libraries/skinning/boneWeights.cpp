#include "boneWeights.hpp"

#include "error.hpp"

#include <algorithm>
#include <cmath>

namespace aqua
{

namespace
{

Vector toVector(const Vector3d& v) { return {v.x(), v.y(), v.z()}; }

double angleBetween(const Vector& u, const Vector& v)
{
    return std::atan2(mag(cross(u, v)), dot(u, v));
}

struct Joint
{
    Vector centre, distalEnd, proximalEnd;
    int proximal;       // segment index of the proximal bone
};

} // namespace

double influenceRatio(double a1, double a2, double a)
{
    const double den = a2 + a1 - 2 * a;
    if (den <= 0) return a1 <= a2 ? 1.0 : 0.0;      // both cones contain d: the nearer bone
    return std::clamp((a2 - a) / den, 0.0, 1.0);
}

double smoothStep(double r)
{
    r = std::clamp(r, 0.0, 1.0);
    const double r2 = r * r;
    return r2 * (6.2 + r * (-14.8 + r * (16 - 6.4 * r)));
}

std::vector<double> boneWeights
(
    std::span<const Vector> points,
    std::span<const Segment> segmentOf,
    const Skeleton& sk,
    const BoneWeightParameters& p
)
{
    AQUA_CHECK(points.size() == segmentOf.size(), "one segment per point");
    AQUA_CHECK(p.blendRadius > 0 && p.limitAngle >= 0, "a positive blend radius");
    const Vector O = toVector(sk.thoraxOrigin), S = toVector(sk.shoulder), E = toVector(sk.elbow),
                 W = toVector(sk.wrist), H = toVector(sk.handEnd);
    // joint k (0 shoulder, 1 elbow, 2 wrist) between segments k (proximal) and k + 1 (distal);
    // the shoulder's proximal bone points at the trunk: IJ, lowered with a lowered arm (skeleton.hpp)
    const Vector trunk = toVector(shoulderProximalReference(sk));
    const Joint joints[3] = {{S, E, trunk, 0}, {E, W, S, 1}, {W, H, E, 2}};
    // bone [p, q] of segments 1..3
    const Vector boneStart[4] = {O, S, E, W}, boneEnd[4] = {S, E, W, H};

    std::vector<double> w(points.size() * 5, 0.0);
    for (std::size_t i = 0; i < points.size(); ++i)
    {
        const int s = static_cast<int>(segmentOf[i]);
        const Vector& x = points[i];
        int k;                  // the blending joint
        if (s == 0) k = 0;
        else if (s == 3) k = 2;
        else
        {
            const Vector b = boneEnd[s] - boneStart[s];
            const double e = dot(x - boneStart[s], b) / magSqr(b);
            k = e < 0.5 ? s - 1 : s;
        }
        const Joint& J = joints[k];
        const Vector d = x - J.centre;
        const double r = influenceRatio(angleBetween(d, J.distalEnd - J.centre),
                                        angleBetween(d, J.proximalEnd - J.centre), p.limitAngle);
        const double share = smoothStep(r);
        const bool ownDistal = s == J.proximal + 1;
        const Vector b1 = J.distalEnd - J.centre, b2 = J.proximalEnd - J.centre;
        Vector n = b1 / mag(b1) - b2 / mag(b2);
        n /= mag(n);
        const double axial = std::abs(dot(d, n));
        const double f = 1 - smoothStep(std::min(axial / p.blendRadius, 1.0));
        const double distal = ownDistal ? 1 - f * (1 - share) : f * share;
        w[5 * i + 1 + static_cast<std::size_t>(J.proximal)] = 1 - distal;
        w[5 * i + 2 + static_cast<std::size_t>(J.proximal)] = distal;
    }
    return w;
}

} // namespace aqua
