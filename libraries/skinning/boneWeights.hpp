// Skin weights on the body surface from the skeleton: thesis Algorithm 1 (after Yang & Zhang
// 2005), with the symmetric influence ratio of METHOD.md section 2.
//
// Bones of the chain thorax - upperArm - forearm - hand, joints shoulder, elbow, wrist
// (skeleton.hpp). At joint J with centre c, distal bone b1 (c -> the distal joint) and proximal
// bone b2 (c -> the proximal joint; for the shoulder c -> thoraxOrigin, the clavicle), a point
// x at d = x - c makes the angles a1 = angle(d, b1), a2 = angle(d, b2), and
//     r = clamp((a2 - a) / (a2 + a1 - 2a), 0, 1)         (a: the limit angle, rad)
//     s = -6.4 r^5 + 16 r^4 - 14.8 r^3 + 6.2 r^2           (the distal bone's share at J)
// r = 1 inside the distal cone (a1 <= a), 0 inside the proximal cone (a2 <= a).
//
// Which joint blends a point (the choice made here, documented because Algorithm 1 leaves it
// open): each body point belongs to the segment of its patch (scanToMesh writes one patch per
// segment). Its endpoint parameter along its own bone [p, q] (Jacobson & Sorkine 2011),
//     e = ((x - p) . (q - p)) / |q - p|^2,
// picks the nearer joint: the proximal one for e < 1/2, the distal one otherwise (the hand and
// the thorax have one joint each). The share is then tapered towards the point's own segment
// with the distance from the joint's bisecting plane (through c, normal n = unit(b1/|b1| -
// b2/|b2|), where a1 = a2), f = 1 - smoothStep(clamp(|d . n| / R, 0, 1)) (R the blend radius,
// m), so that the angle-based ratio acts only near the joint:
//     own segment distal at J:   s' = 1 - f (1 - s)       own segment proximal:  s' = f s
// and the point's weights are 1 - s' on the proximal and s' on the distal segment of J: two
// non-zero entries that sum to one (partition of unity), each in [0, 1], and exactly 1 on the
// own segment beyond R from that plane (rigid parts). On the plane f = 1 on both sides, so the
// weights agree across a patch boundary that lies on it (scanToMesh cuts the segments at the
// joints' planes); a boundary off the plane by delta jumps by at most 1 - f(delta).
//
// Weights columns: influence 0 is the world (0 on the body), then thorax, upperArm, forearm,
// hand (Segment + 1).
#pragma once

#include "skeleton.hpp"
#include "vector.hpp"

#include <span>
#include <vector>

namespace aqua
{

struct BoneWeightParameters
{
    double limitAngle = 0.35;       // rad (~20 degrees): cone of a single bone
    double blendRadius = 0.12;      // m: beyond it from the joint, weight 1 on the own segment
};

//- The influence ratio r (METHOD.md section 2); angles in rad.
double influenceRatio(double a1, double a2, double limitAngle);

//- -6.4 r^5 + 16 r^4 - 14.8 r^3 + 6.2 r^2 (r clamped to [0, 1]).
double smoothStep(double r);

//- Weights (nPoints x 5: world thorax upperArm forearm hand) of body points at `points` (m),
//  each on the segment `segmentOf[i]`.
std::vector<double> boneWeights
(
    std::span<const Vector> points,
    std::span<const Segment> segmentOf,
    const Skeleton& skeleton,
    const BoneWeightParameters& parameters
);

} // namespace aqua
