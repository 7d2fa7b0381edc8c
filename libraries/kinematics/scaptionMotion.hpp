// An analytic scaption: the humerus elevated and lowered as a triangle wave, in a plane at a
// given angle from the sagittal plane, the elbow and wrist fixed (the swimming tutorial's
// motion; issue 5).
//
// Elevation theta(t) (angle between the humerus, shoulder -> elbow, and the downward vertical
// -Y): theta_min at t = 0, rising at a constant rate to theta_max at t = T/2, back to
// theta_min at T, periodic. The plane of elevation contains -Y and d = cos(phi) X + sin(phi) Z
// (phi = 0: flexion in the sagittal plane; phi = 90 deg: abduction in the frontal plane;
// scaption ~30-40 deg); the humerus turns in it about n = d x Y through the shoulder centre S.
// The upper arm, forearm and hand move as one rigid body:
//     M_0s(t) = D(t) M_0s,rest,   D(t) = [Q(t), S - Q(t) S; 0 1],   Q(t) = Rot(n, theta(t)) Q_0,
// with Q_0 the smallest rotation taking the rest humerus onto -Y (the identity for an arm
// hanging at rest), so that the humerus is exactly at elevation theta(t) in the plane. The
// thorax does not move. Velocities are analytic: omega = theta'(t) n for the three moving
// segments, theta' = +-2 (theta_max - theta_min) / T; alpha = 0 (the instantaneous reversals at
// t = kT/2 are not differentiable; there the rising value of theta' is taken); the origin o of
// a moving segment has v = omega x (o - S), a = omega x (omega x (o - S)).
#pragma once

#include "segmentKinematics.hpp"
#include "skeleton.hpp"

namespace aqua
{

struct ScaptionParameters
{
    double minElevation = 0;            // rad
    double maxElevation = 0;            // rad
    double period = 1;                  // s
    double planeAngle = 0;              // rad, from the sagittal plane towards lateral
};

//- Q_0: the smallest rotation taking the rest humerus (shoulder -> elbow) onto -Y; a humerus
//  pointing straight up turns by pi about `fallbackAxis` (unit). Shared by the analytic motions.
Matrix3d humerusOntoDownward(const Skeleton& skeleton, const Vector3d& fallbackAxis);

class ScaptionMotion
{
public:
    ScaptionMotion(const Skeleton& skeleton, const ScaptionParameters& parameters);

    double elevation(double t) const;       // rad
    double elevationRate(double t) const;   // rad/s
    const Vector3d& axis() const { return n_; }

    //- The poses at time t (s), indexed by Segment.
    std::array<Pose, nSegments> poses(double t) const;

    //- Poses, velocities and accelerations at the times t_i = i / rate (rate in Hz) for
    //  i = 0 .. round(duration rate) (duration in s).
    SegmentKinematics sample(double rate, double duration) const;

private:
    Matrix3d Q(double t) const;

    Skeleton skeleton_;
    ScaptionParameters p_;
    std::array<Pose, nSegments> rest_;
    Vector3d n_;            // rotation axis (unit)
    Matrix3d Q0_;           // rest humerus -> -Y
};

} // namespace aqua
