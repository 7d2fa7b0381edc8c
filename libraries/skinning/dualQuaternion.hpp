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

#include <cmath>
#include <numbers>

namespace aqua
{

namespace detail
{

// Coefficients of Rodrigues' formulas: sin(a)/a, (1 - cos a)/a^2, (a - sin a)/a^3.
inline void rodrigues(double a, double& A, double& B, double& C)
{
    if (a < 1e-4)
    {
        const double a2 = a * a;
        A = 1 - a2 / 6;
        B = 0.5 - a2 / 24;
        C = 1.0 / 6 - a2 / 120;
    }
    else
    {
        double s, c;
        ::sincos(a, &s, &c);
        A = s / a;
        B = (1 - c) / (a * a);
        C = (a - s) / (a * a * a);
    }
}

// sin and cos of h in [0, pi/2] by their Taylor series to h^21 and h^20 (truncation below
// 3e-16 there), several times faster than the library's sincos with its range reduction: the
// screw blend's per-point cost.
inline void sinCosHalf(double h, double& s, double& c)
{
    // sin(h)/h = sum_k (-1)^k h^2k / (2k+1)!,  cos(h) = sum_k (-1)^k h^2k / (2k)!,  k = 0 .. 10
    static constexpr double sinCoeff[11] = {1.0, -0.16666666666666666, 0.008333333333333333, -0.0001984126984126984, 2.7557319223985893e-06, -2.505210838544172e-08, 1.6059043836821613e-10, -7.647163731819816e-13, 2.8114572543455206e-15, -8.22063524662433e-18, 1.9572941063391263e-20};
    static constexpr double cosCoeff[11] = {1.0, -0.5, 0.041666666666666664, -0.001388888888888889, 2.48015873015873e-05, -2.755731922398589e-07, 2.08767569878681e-09, -1.1470745597729725e-11, 4.779477332387385e-14, -1.5619206968586225e-16, 4.110317623312165e-19};
    const double h2 = h * h;
    double ps = sinCoeff[10], pc = cosCoeff[10];
    for (int k = 9; k >= 0; --k)
    {
        ps = ps * h2 + sinCoeff[k];
        pc = pc * h2 + cosCoeff[k];
    }
    s = h * ps;
    c = pc;
}

} // namespace detail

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
//- The same with xi = (omega, v) as plain vectors (inline: the blending's hot loop).
inline Vector applyTwist(const Vector& w, const Vector& v, const Vector& x)
{
    double A, B, C;
    const double a = mag(w);
    if (a >= 1e-4 && a <= std::numbers::pi)
    {
        double s2, c2;
        detail::sinCosHalf(0.5 * a, s2, c2);
        const double inv = 1 / a, sa = 2 * s2 * c2;
        A = sa * inv;
        B = 2 * s2 * s2 * inv * inv;
        C = (a - sa) * inv * inv * inv;
    }
    else
    {
        detail::rodrigues(a, A, B, C);
    }
    const Vector wx = cross(w, x), wv = cross(w, v);
    return x + A * wx + B * cross(w, wx) + v + B * wv + C * cross(w, wv);
}


//- Screw linear interpolation: a exp(u log(a^-1 b)), u in [0, 1] (the shortest screw).
DualQuaternion sclerp(const DualQuaternion& a, const DualQuaternion& b, double u);

} // namespace aqua
