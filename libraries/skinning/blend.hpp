// Blending the rigid transforms of several influences (bones, and the fixed world) at a point
// with its weights (METHOD.md section 3; architecture.md section 6):
//
//   linear          x' = (sum_j w_j T_j) x                   (LBS; collapses under twist, the
//                                                            "candy wrapper"; for comparison)
//   dualQuaternion  x' = b x, b = sum_j w_j s_j q_j / |sum_j w_j s_j q_j.real|   (Kavan et al.
//                   2008, thesis Algorithm 4) with s_j = +-1 putting q_j in the hemisphere of
//                   the pivot, the influence of largest weight at the point
//   screw           x' = exp(sum_j w_j log T_j) x             (blending in the logarithm, the
//                   screw coordinates of logTwist(); each T_j with |angle| <= pi)
//
// Why screw for the volume: along a blend of one segment turned by theta with the fixed world,
// screw blending turns a point by exactly w theta about the segment's screw axis, so the
// Jacobian det = 1 + theta grad(w) . (a x x) of architecture.md is what the harmonic weights
// control; dualQuaternion blending turns it by 2 atan2(w sin(theta/2), 1 - w + w cos(theta/2)),
// whose slope at w = 1/2 is 4 tan(theta/4) (4 rad per unit weight at theta = 180 degrees
// instead of pi), and inverts cells earlier. On the skin both keep the volume under twist;
// dualQuaternion is the method's choice there (thesis Algorithm 4). For a point whose weights
// are all on one influence the three methods give that influence's rigid transform exactly.
//
// BlendTransforms is the per-time workspace: the transforms of all influences in the three
// forms the blends need, computed once per time (not per point), so blending a point
// allocates nothing.
#pragma once

#include "dualQuaternion.hpp"
#include "error.hpp"

#include <array>
#include <span>
#include <string>
#include <vector>

namespace aqua
{

enum class BlendMethod { linear, dualQuaternion, screw };

//- "linear", "dualQuaternion", "screw"
const std::vector<std::string>& blendMethodNames();
std::string blendMethodName(BlendMethod m);
//- The method of a name; a FatalIOError at `where` (keyword `keyword`) listing the valid names.
BlendMethod blendMethod(const std::string& name, const SourceLocation& where, const std::string& keyword);

inline constexpr std::size_t maxInfluences = 8;

struct BlendTransforms
{
    std::size_t n = 0;
    std::array<DualQuaternion, maxInfluences> q;            // unit dual quaternions
    std::array<std::array<double, 12>, maxInfluences> M;    // [R t] row by row
    std::array<Twist, maxInfluences> xi;                    // logTwist(q)
    std::array<std::array<double, 6>, maxInfluences> xiFlat;  // (omega, v) of xi, flat
    std::array<std::size_t, maxInfluences> moving;          // influences with a non-zero twist
    std::size_t nMoving = 0;
    std::array<std::array<double, maxInfluences>, maxInfluences> sign;   // [pivot][j]: +-1

    void set(std::span<const DualQuaternion> transforms);
};

//- The blended position (m) of the rest point x with weights w (w.size() == T.n).
Vector blendPoint(BlendMethod method, const BlendTransforms& T, std::span<const double> w, const Vector& x);

//- out[i] = blendPoint(method, T, row i of w, x[i]) for every i with select[i] == selected
//  (w: #x by T.n, row-major); the other out[i] are left as they are.
void blendPoints
(
    BlendMethod method,
    const BlendTransforms& T,
    std::span<const double> w,
    std::span<const Vector> x,
    std::span<const char> select,
    char selected,
    std::span<Vector> out
);

} // namespace aqua
