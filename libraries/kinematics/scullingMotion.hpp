// An analytic sculling stroke: the hand sweeps a periodic figure of eight, driven by harmonics
// of the shoulder and elbow angles (issue 5; the sculling tutorial's motion).
//
// Angles (rad) as Fourier series of the stroke frequency w = 2 pi / period,
//     q(t) = mean + sum_k a_k sin(n_k w t + phi_k),
// for the humerus elevation theta (from the downward vertical -Y), the plane of elevation phi
// (from the sagittal plane towards lateral, as scaptionMotion.hpp), the humeral axial
// rotation psi (right-handed about the humerus's distal direction: external rotation of the
// right arm +) and the elbow flexion epsilon (from the rest
// pose, about the elbow's hinge through the elbow: the forearm's rest Z made normal to the
// rest humerus and forearm, or to the humerus alone if the elbow is straight; on the mannequin
// that is the epicondyles' line, straight or flexed. The upper arm's rest Z of METHOD.md
// follows US: for a straight elbow it is the palm's normal, not the hinge).
// Sweeping phi at w and theta at 2w
// draws the figure of eight of sculling (the defaults below). Poses, with S and E the rest
// shoulder and elbow centres and Q0 the smallest rotation taking the rest humerus onto -Y:
//     Q(t)  = Rot(n(phi), theta) Rot(-Y, psi) Q0,     n(phi) = d(phi) x Y,  d = (cos phi, 0, sin phi)
//     D1(t) = [Q, S - Q S],   D2(t) = D1 [F, E - F E],   F = Rot(hinge, epsilon)
//     M_upperArm = D1 M_rest,   M_forearm = D2 M_rest,   M_hand = D2 M_rest   (wrist fixed)
// The thorax does not move. Velocities and accelerations: central differences of the analytic
// poses with step 1e-4 s, the rotation through its logarithm (poseDerivatives.hpp's scheme):
// errors about 1e-6 relative.
#pragma once

#include "segmentKinematics.hpp"
#include "skeleton.hpp"

#include <functional>
#include <vector>

namespace aqua
{

struct Harmonic
{
    double order = 1;       // n_k: multiple of the stroke frequency
    double amplitude = 0;   // rad
    double phase = 0;       // rad
};

struct AngleSeries
{
    double mean = 0;                    // rad
    std::vector<Harmonic> harmonics;

    double value(double omegaT) const;  // omegaT = w t (rad)
};

struct ScullingParameters
{
    double period = 1.2;                // s
    AngleSeries elevation{1.4, {{2, 0.17, 0}}};         // 80 deg +- 10 deg at 2 w
    AngleSeries planeAngle{1.05, {{1, 0.7, 0}}};        // 60 deg +- 40 deg at w
    AngleSeries axialRotation{0, {{1, 0.5, 1.5708}}};   // +- 29 deg, a quarter period ahead
    AngleSeries elbowFlexion{0.5, {{1, 0.26, 0}}};      // 29 deg +- 15 deg
};

class ScullingMotion
{
public:
    ScullingMotion(const Skeleton& skeleton, const ScullingParameters& parameters);

    //- The poses at time t (s), indexed by Segment.
    std::array<Pose, nSegments> poses(double t) const;

    //- The elbow's flexion axis (unit, inertial frame, rest pose).
    const Vector3d& flexionAxis() const { return flexionAxis_; }

    //- Poses, velocities and accelerations at t_i = i / rate, i = 0 .. round(duration rate).
    SegmentKinematics sample(double rate, double duration) const;

private:
    Skeleton skeleton_;
    ScullingParameters p_;
    std::array<Pose, nSegments> rest_;
    Matrix3d Q0_;
    Vector3d flexionAxis_;
};

//- Fill omega, alpha, velocity, acceleration at the times K.time from `poses(t)` by central
//  differences of step h (s) (the rotation through its logarithm).
void differentiateAnalytic
(
    const std::function<std::array<Pose, nSegments>(double)>& poses,
    SegmentKinematics& K,
    double h = 1e-4
);

} // namespace aqua
