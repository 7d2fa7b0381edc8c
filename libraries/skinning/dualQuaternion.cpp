#include "dualQuaternion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace aqua
{

Quaternion operator*(const Quaternion& a, const Quaternion& b)
{
    return
    {
        a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
        a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
        a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
        a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w
    };
}

namespace
{

Quaternion scaled(const Quaternion& q, double s) { return {s * q.w, s * q.x, s * q.y, s * q.z}; }

Vector toVector(const Vector3d& v) { return {v.x(), v.y(), v.z()}; }

} // namespace

Quaternion quaternionFromMatrix(const Matrix3d& R)
{
    const double tr = R(0, 0) + R(1, 1) + R(2, 2);
    Quaternion q;
    if (tr >= R(0, 0) && tr >= R(1, 1) && tr >= R(2, 2))
    {
        const double s = 2 * std::sqrt(std::max(1 + tr, 0.0));
        q = {s / 4, (R(2, 1) - R(1, 2)) / s, (R(0, 2) - R(2, 0)) / s, (R(1, 0) - R(0, 1)) / s};
    }
    else if (R(0, 0) >= R(1, 1) && R(0, 0) >= R(2, 2))
    {
        const double s = 2 * std::sqrt(std::max(1 + 2 * R(0, 0) - tr, 0.0));
        q = {(R(2, 1) - R(1, 2)) / s, s / 4, (R(0, 1) + R(1, 0)) / s, (R(0, 2) + R(2, 0)) / s};
    }
    else if (R(1, 1) >= R(2, 2))
    {
        const double s = 2 * std::sqrt(std::max(1 + 2 * R(1, 1) - tr, 0.0));
        q = {(R(0, 2) - R(2, 0)) / s, (R(0, 1) + R(1, 0)) / s, s / 4, (R(1, 2) + R(2, 1)) / s};
    }
    else
    {
        const double s = 2 * std::sqrt(std::max(1 + 2 * R(2, 2) - tr, 0.0));
        q = {(R(1, 0) - R(0, 1)) / s, (R(0, 2) + R(2, 0)) / s, (R(1, 2) + R(2, 1)) / s, s / 4};
    }
    const double n = std::sqrt(dot(q, q));
    q = scaled(q, (q.w < 0 ? -1.0 : 1.0) / n);
    return q;
}

Matrix3d rotationMatrix(const Quaternion& q)
{
    const double w = q.w, x = q.x, y = q.y, z = q.z;
    Matrix3d R;
    R << 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
         2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
         2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y);
    return R;
}

DualQuaternion dualQuaternion(const Matrix3d& R, const Vector3d& t)
{
    DualQuaternion q;
    q.real = quaternionFromMatrix(R);
    q.dual = scaled(Quaternion{0, t.x(), t.y(), t.z()} * q.real, 0.5);
    return q;
}

DualQuaternion dualQuaternion(const Pose& M)
{
    return dualQuaternion(Matrix3d(M.topLeftCorner<3, 3>()), Vector3d(M.topRightCorner<3, 1>()));
}

Vector3d translation(const DualQuaternion& q)
{
    const Quaternion t = q.dual * conjugate(q.real);
    return {2 * t.x, 2 * t.y, 2 * t.z};
}

Pose toPose(const DualQuaternion& q)
{
    return makePose(rotationMatrix(q.real), translation(q));
}

DualQuaternion operator*(const DualQuaternion& a, const DualQuaternion& b)
{
    const Quaternion d1 = a.real * b.dual, d2 = a.dual * b.real;
    return {a.real * b.real, {d1.w + d2.w, d1.x + d2.x, d1.y + d2.y, d1.z + d2.z}};
}

DualQuaternion inverse(const DualQuaternion& q)
{
    return {conjugate(q.real), conjugate(q.dual)};
}

DualQuaternion normalised(const DualQuaternion& q)
{
    const double n = std::sqrt(dot(q.real, q.real));
    const Quaternion r = scaled(q.real, 1 / n);
    Quaternion d = scaled(q.dual, 1 / n);
    const double rd = dot(r, d);
    d = {d.w - rd * r.w, d.x - rd * r.x, d.y - rd * r.y, d.z - rd * r.z};
    return {r, d};
}

Vector transformPoint(const DualQuaternion& q, const Vector& x)
{
    // x + 2 w (v x x) + 2 v x (v x x) + t
    const Vector v{q.real.x, q.real.y, q.real.z};
    const Vector c = cross(v, x);
    const Quaternion tq = q.dual * conjugate(q.real);
    return x + 2 * q.real.w * c + 2 * cross(v, c) + Vector{2 * tq.x, 2 * tq.y, 2 * tq.z};
}

Twist logTwist(const DualQuaternion& qIn)
{
    const DualQuaternion q = qIn.real.w < 0
        ? DualQuaternion{scaled(qIn.real, -1), scaled(qIn.dual, -1)} : qIn;
    const Vector3d u(q.real.x, q.real.y, q.real.z);
    const double s = u.norm();
    const double angle = 2 * std::atan2(s, q.real.w);
    Twist xi;
    xi.omega = s < 1e-300 ? Vector3d::Zero() : Vector3d(u * (angle / s));
    if (s < 1e-300 || angle < 1e-8) xi.omega = 2 * u / q.real.w;
    // v = V^-1 t, V^-1 = I - K/2 + c K^2, c = (1 - a sin a / (2 (1 - cos a))) / a^2.
    const Vector3d t = translation(q);
    const double a = xi.omega.norm();
    const double c = a < 1e-4
        ? 1.0 / 12 + a * a / 720
        : (1 - a * std::sin(a) / (2 * (1 - std::cos(a)))) / (a * a);
    const Vector3d Kt = xi.omega.cross(t);
    xi.v = t - 0.5 * Kt + c * xi.omega.cross(Kt);
    return xi;
}

DualQuaternion expTwist(const Twist& xi)
{
    double A, B, C;
    detail::rodrigues(xi.omega.norm(), A, B, C);
    const Vector3d t = xi.v + B * xi.omega.cross(xi.v) + C * xi.omega.cross(xi.omega.cross(xi.v));
    DualQuaternion q;
    // The quaternion straight from the rotation vector (exact at any angle), not from R.
    const double a = xi.omega.norm();
    const double h = a < 1e-8 ? 0.5 - a * a / 48 : std::sin(a / 2) / a;
    q.real = {std::cos(a / 2), h * xi.omega.x(), h * xi.omega.y(), h * xi.omega.z()};
    q.dual = scaled(Quaternion{0, t.x(), t.y(), t.z()} * q.real, 0.5);
    return q;
}

Vector applyTwist(const Twist& xi, const Vector& x)
{
    return applyTwist(toVector(xi.omega), toVector(xi.v), x);
}

DualQuaternion sclerp(const DualQuaternion& a, const DualQuaternion& b, double u)
{
    Twist xi = logTwist(inverse(a) * b);
    xi.omega *= u;
    xi.v *= u;
    return normalised(a * expTwist(xi));
}

} // namespace aqua
