// Synthetic markers for tests and tutorials: landmarks carried by the segments of a known
// motion, sampled at a rate, with optional noise and gaps (issue 5's synthetic-marker writer;
// write them with writeC3d.hpp or writeTrc.hpp).
//
// Each landmark rides on one segment (IJ PX C7 T8: thorax; GH EL EM: upper arm; US RS:
// forearm; M3: hand): its coordinates in that segment's rest frame, M_s,rest^-1 L_rest, are
// mapped by the segment's pose at each time, L(t) = M_s(t) M_s,rest^-1 L_rest. The rest frames
// are those the landmarks define (segmentFrames.hpp), so a segment frame rebuilt from the
// synthetic markers is M_s(t) M_s,rest^-1 segmentPoses(L_rest)[s]; for poses(t) = D_s(t)
// restPoses this is D_s(t) segmentPoses(L_rest)[s]. Noise: independent normal errors of standard
// deviation `noise` (m) on every coordinate, from a seeded generator (reproducible).
#pragma once

#include "markerData.hpp"
#include "segmentFrames.hpp"
#include "skeleton.hpp"

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace aqua
{

struct MarkerGap
{
    std::string landmark;       // e.g. "EL"
    int firstFrame = 0;         // 0-based
    int nFrames = 0;
};

struct SyntheticMarkerOptions
{
    double rate = 100;                  // Hz
    double duration = 1;                // s; frames at i / rate, i = 0 .. round(duration rate)
    double noise = 0;                   // m, standard deviation per coordinate
    unsigned seed = 1;
    std::vector<MarkerGap> gaps;
    std::string labelPrefix;            // e.g. "subject:"
};

//- Landmarks consistent with a skeleton's rest frames (restPoses()), for synthetic markers when
//  no measured landmarks exist: IJ at the thorax origin, PX 0.18 m below it, C7 0.12 m behind
//  and 0.05 m above it, T8 0.18 m below C7; GH at the shoulder; EL/EM at the elbow -+ 0.04 m
//  along the upper arm's Z; US 0.01 m anterior of the wrist (so that a straight elbow still
//  defines the upper arm's Z), RS 0.05 m from US along the forearm's Z; M3 at the hand end (m).
//  Their segment frames (segmentFrames.hpp) are within 10 degrees and 0.01 m of restPoses().
Landmarks syntheticLandmarks(const Skeleton& skeleton);

//- `poses(t)`: the segment poses at t; `restPoses`: the poses in the rest pose of `rest`.
MarkerData synthesizeMarkers
(
    const std::function<std::array<Pose, nSegments>(double)>& poses,
    const std::array<Pose, nSegments>& restPoses,
    const Landmarks& rest,
    const SyntheticMarkerOptions& options
);

} // namespace aqua
