// The rest pose of the right upper limb as joint centres, and the segment frames it implies.
//
// constant/skeleton (an OpenFOAM dictionary; m, inertial frame, Y up, X anterior, Z right):
//
//     thoraxOrigin (0 1.45 0);            // IJ, the thorax frame's origin
//     joints
//     {
//         shoulder (0 1.40 0.18);         // glenohumeral centre
//         elbow    (0 1.10 0.18);
//         wrist    (0 0.85 0.18);
//         handEnd  (0 0.66 0.18);         // tip of the hand (middle finger)
//     }
//
// Each joint may also be written as a dictionary with a `centre` entry (`shoulder { centre
// (...); }`), as makeMannequin's fuller skeleton does. Rest-pose frames (restPoses()), METHOD.md
// section 1 as far as joint centres allow:
//   thorax     origin thoraxOrigin, axes those of the inertial frame (upright, facing +X);
//   upper arm  origin shoulder, Y = unit(shoulder - elbow), Z = unit((wrist - elbow) x Y)
//              (the METHOD.md formula with the wrist for US), or, for a straight elbow, the
//              inertial Z made perpendicular to Y; X = Y x Z;
//   forearm    origin wrist (for US), Y = unit(elbow - wrist), Z = the upper arm's Z made
//              perpendicular to Y, X = Y x Z;
//   hand       origin handEnd (standing in for M3), Y = unit(wrist - handEnd), Z = the
//              forearm's Z made perpendicular to Y, X = Y x Z.
// The optional `segments` block (doc/caseFiles.md) gives the frames themselves, computed by
// makeMannequin from the landmarks exactly as METHOD.md section 1 says:
//     segments { thorax { parent none; origin (x y z); axes ((Xx Xy Xz) (Yx Yy Yz) (Zx Zy Zz)); } ... }
// and then restPoses() returns those. A missing entry is a FatalIOError naming the file and
// keyword; axes that are not orthonormal and right-handed (to 1e-6) are refused too.
//
// constant/landmarks: `IJ (x y z); PX (...); ...` for the 13 landmarks of METHOD.md section 1
// (IJ PX C7 T8 AC GH EL EM US RS M3 M5 FT), m, rest pose; readLandmarks() reads it.
#pragma once

#include "dictionary.hpp"
#include "segmentFrames.hpp"

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace aqua
{

struct Skeleton
{
    std::string source;         // the file read, or "built-in default"
    Vector3d thoraxOrigin;      // m
    Vector3d shoulder;          // m
    Vector3d elbow;             // m
    Vector3d wrist;             // m
    Vector3d handEnd;           // m
    //- Rest-pose frames from the `segments` block, indexed by Segment; absent: from the joints.
    std::optional<std::array<Pose, nSegments>> frames;
};

//- An adult's right arm hanging at the side (the dimensions of the example above).
Skeleton defaultSkeleton();

//- Read from a constant/skeleton dictionary.
Skeleton readSkeleton(const Dictionary& dict);

//- The rest-pose segment frames, indexed by Segment.
std::array<Pose, nSegments> restPoses(const Skeleton& skeleton);

//- Where the trunk is seen from the shoulder, for the shoulder's proximal bone direction (the
//  cut plane between thorax and upper arm, bodySegments.hpp; the shoulder's influence ratio,
//  boneWeights.hpp): the thorax origin (IJ) while the humerus points at or above the
//  horizontal (the thorax frame's X-Z plane of restPoses()). Below it, the direction from the
//  shoulder to IJ is turned down the trunk, in the vertical plane through it, by 3.5 times the
//  humerus' angle below the horizontal, up to 67 degrees (reached 19 degrees below it), and
//  never past 85 degrees below the horizontal: with
//  IJ's direction, the plane bisecting it and the humerus of a lowered arm runs down through
//  the trunk's side, which the arm's patch then takes (measured, rest poses 40-70 degrees of
//  elevation: the lower trunk's front on the upper arm's patch, 4 times its volume).
//  Returned at IJ's distance from the shoulder (m).
Vector3d shoulderProximalReference(const Skeleton& skeleton);

//- The entries of constant/skeleton for `skeleton` (joints as `name { centre (...); }`, and
//  the segments block when it has frames).
Dictionary skeletonDictionary(const Skeleton& skeleton);

//- Read constant/landmarks: every name of landmarkNames() (kinematicsSettings.hpp) must be there (FatalIOError naming
//  the file and the missing keyword).
std::map<std::string, Vector3d> readLandmarks(const Dictionary& dict);

//- The landmarks the segment frames need, from a map with every name of landmarkNames().
Landmarks frameLandmarks(const std::map<std::string, Vector3d>& landmarks);

} // namespace aqua
