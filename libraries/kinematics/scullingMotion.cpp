#include "scullingMotion.hpp"

#include "error.hpp"
#include "scaptionMotion.hpp"

#include <cmath>
#include <functional>
#include <numbers>

namespace aqua
{

double AngleSeries::value(double omegaT) const
{
    double q = mean;
    for (const Harmonic& h : harmonics) q += h.amplitude * std::sin(h.order * omegaT + h.phase);
    return q;
}

ScullingMotion::ScullingMotion(const Skeleton& skeleton, const ScullingParameters& parameters)
:
    skeleton_(skeleton),
    p_(parameters),
    rest_(restPoses(skeleton))
{
    AQUA_CHECK(p_.period > 0, "a positive period");
    Q0_ = humerusOntoDownward(skeleton, Vector3d::UnitZ());
    // The hinge: the forearm's rest Z made normal to the humerus and to the forearm's line
    // (with a straight elbow, to the humerus only)
    const Vector3d h = (skeleton.elbow - skeleton.shoulder).normalized();
    const Vector3d f = (skeleton.wrist - skeleton.elbow).normalized();
    const Vector3d g = f - f.dot(h) * h;
    const Vector3d z = rest_[static_cast<std::size_t>(Segment::forearm)].block<3, 1>(0, 2);
    Vector3d hinge = z - z.dot(h) * h;
    if (g.norm() > 1e-6) hinge -= hinge.dot(g.normalized()) * g.normalized();
    flexionAxis_ = hinge.normalized();
}

std::array<Pose, nSegments> ScullingMotion::poses(double t) const
{
    const double wt = 2 * std::numbers::pi * t / p_.period;
    const double theta = p_.elevation.value(wt), phi = p_.planeAngle.value(wt);
    const double psi = p_.axialRotation.value(wt), eps = p_.elbowFlexion.value(wt);
    const Vector3d d(std::cos(phi), 0, std::sin(phi));
    const Vector3d n = d.cross(Vector3d::UnitY()).normalized();
    const Matrix3d Q = axisAngle(n, theta) * axisAngle(-Vector3d::UnitY(), psi) * Q0_;
    const Pose D1 = makePose(Q, skeleton_.shoulder - Q * skeleton_.shoulder);
    const Matrix3d F = axisAngle(flexionAxis_, eps);
    const Pose D2 = D1 * makePose(F, skeleton_.elbow - F * skeleton_.elbow);
    std::array<Pose, nSegments> M = rest_;
    M[1] = D1 * rest_[1];
    M[2] = D2 * rest_[2];
    M[3] = D2 * rest_[3];
    return M;
}

void differentiateAnalytic
(
    const std::function<std::array<Pose, nSegments>(double)>& poses,
    SegmentKinematics& K,
    double h
)
{
    for (std::size_t i = 0; i < K.nFrames(); ++i)
    {
        const double t = K.time[i];
        const auto Mm = poses(t - h), M0 = poses(t), Mp = poses(t + h);
        for (std::size_t s = 0; s < nSegments; ++s)
        {
            SegmentMotion& m = K.segments[s];
            const Matrix3d Rm = Mm[s].topLeftCorner<3, 3>(), R0 = M0[s].topLeftCorner<3, 3>(), Rp = Mp[s].topLeftCorner<3, 3>();
            const Vector3d om = Mm[s].topRightCorner<3, 1>(), o0 = M0[s].topRightCorner<3, 1>(), op = Mp[s].topRightCorner<3, 1>();
            m.M[i] = M0[s];
            m.omega[i] = logSO3(Rp * Rm.transpose()) / (2 * h);
            m.alpha[i] = (logSO3(Rp * R0.transpose()) - logSO3(R0 * Rm.transpose())) / (h * h);
            m.velocity[i] = (op - om) / (2 * h);
            m.acceleration[i] = (op - 2 * o0 + om) / (h * h);
        }
    }
}

SegmentKinematics ScullingMotion::sample(double rate, double duration) const
{
    AQUA_CHECK(rate > 0 && duration >= 0, "a positive rate and a duration");
    const std::size_t n = static_cast<std::size_t>(std::lround(duration * rate)) + 1;
    SegmentKinematics K;
    K.time.resize(n);
    for (SegmentMotion& m : K.segments) m.resize(n);
    for (std::size_t i = 0; i < n; ++i) K.time[i] = static_cast<double>(i) / rate;
    differentiateAnalytic([this](double t) { return poses(t); }, K);
    return K;
}

} // namespace aqua
