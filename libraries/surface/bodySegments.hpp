// Splitting a closed body surface into the segments thorax, upper arm, forearm and hand at
// the joints' planes: the segment patches of the flow mesh and the segments' volumes and
// centres of buoyancy (constant/segmentVolumes).
//
// Each joint j (shoulder, elbow, wrist) has a plane through its centre whose normal bisects
// the proximal and distal bone directions (shoulder: from the trunk, shoulderProximalReference()
// of skeleton.hpp (IJ, lowered with a lowered arm), to GH and GH -> elbow; elbow: the humerus
// and the forearm; wrist: the forearm and the hand), pointing distally. The part of
// the body distal to joint j is the piece of the solid on the plane's positive side that
// holds the hand: on the surface, the triangles reached from the one nearest the hand's tip
// across edges that touch the positive side (a plane may cut the body elsewhere too, e.g. the
// chest, and those pieces stay proximal). A surface point belongs to the most distal joint
// whose distal part holds it; the volumes follow by difference:
//     V_thorax = V_body - V_shoulder,  V_upperArm = V_shoulder - V_elbow, ...
// (and the same for first moments), so the segments sum to the body exactly.
// A distal part that reaches the thorax origin (IJ) means the plane does not separate the
// limb from the trunk (an arm touching the trunk): a FatalError names the joint.
#pragma once

#include "massProperties.hpp"
#include "skeleton.hpp"
#include "triSurface.hpp"

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace aqua
{

struct JointPlane
{
    std::string name;       // shoulder, elbow, wrist
    Plane plane;            // through the joint centre, normal distal
};

//- The planes of the shoulder, elbow and wrist of a skeleton, the hand's tip and the thorax
//  origin (the seeds of the split).
struct SegmentChain
{
    std::array<JointPlane, 3> joints;
    Vector distalTip;           // m, handEnd
    Vector proximalReference;   // m, thoraxOrigin
};

SegmentChain segmentChain(const Skeleton& skeleton);

//- A closed surface split into the four segments, with point classification.
class BodySegments
{
public:
    BodySegments(const TriSurface& surface, const SegmentChain& chain);

    //- Segment (0 thorax .. 3 hand) of a point on or near the surface.
    int segmentOf(const Vector& x) const;

    //- Integrals of the whole body and of each segment, indexed 0..3.
    const VolumeIntegrals& body() const { return body_; }
    const std::array<VolumeIntegrals, 4>& segments() const { return segments_; }

    //- Segment of each triangle of the surface (by its centre).
    std::vector<int> triangleSegments() const;

private:
    std::size_t nearestTriangle(const Vector& x) const;

    const TriSurface& surface_;
    SegmentChain chain_;
    std::vector<Vector> centres_;                   // triangle centres, m
    std::array<std::vector<char>, 3> distal_;       // per joint: triangle in (or next to) the distal part
    VolumeIntegrals body_;
    std::array<VolumeIntegrals, 4> segments_;
    // Uniform grid of triangle centres for nearest-triangle queries.
    BoundBox box_;
    double cell_ = 1;
    std::array<long, 3> n_{1, 1, 1};
    std::vector<std::vector<std::size_t>> grid_;
};

//- Write constant/segmentVolumes (doc/caseFiles.md), atomically.
void writeSegmentVolumes(const std::filesystem::path& file, const BodySegments& segments);

} // namespace aqua
