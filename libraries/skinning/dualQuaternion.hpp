// Unit quaternions and unit dual quaternions of rigid motions (Kavan et al. 2008; METHOD.md
// section 3), and the screw (logarithm) coordinates of a rigid motion.
//
// A rigid motion x -> R x + t is the unit dual quaternion q = r + eps (1/2) (0, t) r, with r
// the unit rotation quaternion (w, x, y, z), |r| = 1, r . d = 0 (d the dual part). q and -q are
// the same motion; quaternionFromMatrix() returns w >= 0 (the hemisphere of the identity), and
// blending flips every quaternion into the hemisphere of a pivot (blend.hpp).
//
// quaternionFromMatrix() is Shepperd's method (1978): it takes the square root of the largest
// of 1 + trace, 1 + 2 R_xx - trace, ... so it never divides by a small number; it is exact at
// 180 degrees (trace = -1), where the Cayley transform of the thesis is singular. The result
// is normalised, so a matrix a little off SO(3) still gives a unit quaternion.
//
// Twist: the screw coordinates xi = (omega, v) of a motion T = exp(xi^) with xi^ = [skew(omega)
// v; 0 0]: |omega| (rad) the rotation angle, omega/|omega| the screw axis direction; for a
// rotation about an axis through the point c, v = -omega x c (plus the slide along the axis).
// logTwist() returns |omega| <= pi; expTwist() is its inverse (Rodrigues' formulas, with
// series below 1e-4 rad so both are accurate at small angles).
#pragma once

#include "homogeneousMatrix.hpp"
#include "vector.hpp"

namespace aqua
{

struct Quaternion
{
    double w = 1, x = 0, y = 0, z = 0;
};

Quaternion operator*(const Quaternion& a, const Quaternion& b);
inline Quaternion conjugate(const Quaternion& q) { return {q.w, -q.x, -q.y, -q.z}; }
inline double dot(const Quaternion& a, const Quaternion& b)
{
    return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}

//- The unit quaternion of a rotation matrix (Shepperd), w >= 0.
Quaternion quaternionFromMatrix(const Matrix3d& R);

//- The rotation matrix of a unit quaternion.
Matrix3d rotationMatrix(const Quaternion& q);

struct DualQuaternion
{
    Quaternion real;                        // rotation
    Quaternion dual{0, 0, 0, 0};            // (1/2) (0, t) real, t in m

    static DualQuaternion identity() { return {}; }
};

//- The unit dual quaternion of x -> R x + t (t in m).
DualQuaternion dualQuaternion(const Matrix3d& R, const Vector3d& t);

//- ... of a pose [R t; 0 1].
DualQuaternion dualQuaternion(const Pose& M);

//- The pose [R t; 0 1] of a unit dual quaternion.
Pose toPose(const DualQuaternion& q);

//- The translation t (m) of a unit dual quaternion: 2 d r*.
Vector3d translation(const DualQuaternion& q);

//- a * b: the motion b followed by a.
DualQuaternion operator*(const DualQuaternion& a, const DualQuaternion& b);

//- The inverse of a unit dual quaternion (its quaternion conjugate).
DualQuaternion inverse(const DualQuaternion& q);

//- q / |q.real|, with the dual part made orthogonal to the real part (a unit dual quaternion).
DualQuaternion normalised(const DualQuaternion& q);

//- R x + t for a unit dual quaternion.
Vector transformPoint(const DualQuaternion& q, const Vector& x);

struct Twist
{
    Vector3d omega = Vector3d::Zero();      // rad: rotation vector
    Vector3d v = Vector3d::Zero();          // m
};

//- The screw coordinates of a unit dual quaternion's motion, |omega| <= pi.
Twist logTwist(const DualQuaternion& q);

//- The unit dual quaternion of exp(xi^).
DualQuaternion expTwist(const Twist& xi);

//- exp(xi^) x, without forming the transform (m).
Vector applyTwist(const Twist& xi, const Vector& x);

//- Screw linear interpolation: a exp(u log(a^-1 b)), u in [0, 1] (the shortest screw).
DualQuaternion sclerp(const DualQuaternion& a, const DualQuaternion& b, double u);

} // namespace aqua
