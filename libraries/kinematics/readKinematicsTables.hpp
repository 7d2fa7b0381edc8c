// Reading constant/kinematics/ back (the tables of writeKinematicsTables.hpp), and the motion
// at any time inside the tables.
//
// Interpolation (kinematicsAt). Between frames i and i+1 (times t_i < t < t_i+1, h = t_i+1 - t_i,
// s = (t - t_i)/h) every quantity is the cubic Hermite polynomial through its two values and
// its two time derivatives, which the tables also hold:
//     origin x           derivatives v           (linearVelocities.dat)
//     rotation R         derivatives dR/dt = skew(omega) R
//     omega              derivatives alpha
//     v                  derivatives a
// and alpha and a, whose derivatives are not tabulated, are interpolated linearly. The
// interpolated R is made a rotation again by taking the nearest rotation (polar decomposition
// through the SVD, det +1). At a frame's time the frame itself is returned, unchanged. A
// motion that is a cubic of time in x (or v quadratic in omega) is reproduced exactly; the error
// of a smooth motion is O(h^4) in the pose and O(h^2) in alpha and a. A time outside
// [t_0, t_n-1] (beyond a tolerance of 1e-9 of the table's duration) is a FatalError.
#pragma once

#include "segmentKinematics.hpp"

#include <array>
#include <filesystem>

namespace aqua
{

//- Read poses.dat, angularVelocities.dat, angularAccelerations.dat, linearVelocities.dat and
//  linearAccelerations.dat of `dir`. A missing file, a short row or a non-number is a
//  FatalIOError naming the file, line and column; so are a column header that does not name
//  the expected columns, times that do not increase, and files whose times differ.
SegmentKinematics readKinematicsTables(const std::filesystem::path& dir);

//- The state of one segment at one time: pose, angular velocity and acceleration, velocity and
//  acceleration of the frame's origin (inertial frame; units as SegmentMotion).
struct SegmentState
{
    Pose M = Pose::Identity();
    Vector3d omega = Vector3d::Zero();
    Vector3d alpha = Vector3d::Zero();
    Vector3d velocity = Vector3d::Zero();
    Vector3d acceleration = Vector3d::Zero();
};

//- The state of segment s at frame i.
SegmentState segmentState(const SegmentKinematics& kinematics, Segment s, std::size_t i);

//- The four segments' states at time t (s), interpolated as described above, indexed by Segment.
std::array<SegmentState, nSegments> kinematicsAt(const SegmentKinematics& kinematics, double t);

//- The nearest rotation to a 3x3 matrix (Frobenius norm; det +1).
Matrix3d nearestRotation(const Matrix3d& A);

} // namespace aqua
