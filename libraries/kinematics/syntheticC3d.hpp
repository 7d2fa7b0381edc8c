// processKinematics -writeSyntheticC3d: the markers of an analytic motion (scaption or sculling
// of system/kinematicsDict) as a C3D file, for tests and the sculling tutorial (issue 5).
// Landmarks: the case's constant/landmarks when there is one (makeMannequin writes it with
// constant/skeleton, whose segment frames are those of these landmarks, so the markers'
// frames at the rest pose are the skeleton's exactly), else syntheticLandmarks(skeleton)
// (synthesizeMarkers.hpp: within 10 degrees of the rest frames); sampled at the motion's
// rate (100 Hz by default) for its duration; labels are the landmark names; with optional
// normal noise (m) and gaps "EL:10:5,M3:100:20" (landmark:first frame (0-based):frames).
// Bad gap specifications are FatalIOErrors naming the option and the valid landmarks.
#pragma once

#include "kinematicsSettings.hpp"
#include "synthesizeMarkers.hpp"

#include <filesystem>
#include <iosfwd>
#include <string>

namespace aqua
{

struct SyntheticC3dRequest
{
    std::filesystem::path file;
    double noise = 0;           // m
    std::string gaps;
    std::filesystem::path landmarks;    // constant/landmarks of the case; not there: syntheticLandmarks()
};

//- The gaps of a specification "L:first:n,..." (`option` names it in errors).
std::vector<MarkerGap> parseGaps(const std::string& spec, const std::string& option);

void writeSyntheticC3d(const KinematicsSettings& settings, const SyntheticC3dRequest& request, std::ostream& log);

} // namespace aqua
