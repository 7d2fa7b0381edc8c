// The inverseDynamics step of a case (issue 7; METHOD.md section 6): the right arm's joint
// forces and moments from the motion (constant/kinematics), the segments' inertia (Dumas et
// al. 2007, etc/segmentParameters), their buoyancy (constant/segmentVolumes) and the water's
// loads (postProcessing/hydroLoads), for several scenarios of one CFD run.
//
// The chain (chainModel.hpp): hand, forearm, upperArm hanging from the thorax, joints wrist,
// elbow, shoulder. Segment frames are those of constant/kinematics (METHOD.md section 1); the
// rest pose (constant/skeleton, else the built-in skeleton, as processKinematics) gives:
//   lengths    upperArm |shoulder - elbow|, forearm |elbow - wrist|, hand |wrist - handEnd| (m)
//   joints     each joint centre in its distal segment's rest frame (fixed in that segment)
//   buoyancy   each centre of buoyancy of constant/segmentVolumes (ICS, rest pose) in its
//              segment's rest frame, so that it is carried with the segment
// Per kinematic frame i: M, W and H of every segment from the tables (segmentKinematics.hpp);
// the water's wrench on each arm segment (force, moment about the ICS origin) and power from
// hydroLoads' <segment>.dat, interpolated linearly to t_i. With fluid loads, only the frames
// inside the hydroLoads tables' times are analysed (the same frames for every scenario).
//
// system/inverseDynamicsDict (doc/inverseDynamics.md):
//     bodyMass        70;                     // kg (required)
//     segmentParameters { table male; }       // segmentInertialParameters.hpp (default male)
//     fluidDensity    1000;                   // kg/m^3 (default: rho of transportProperties,
//                                             //   else 1000)
//     fluidLoads      hydroLoads;             // hydroLoads (default) | none (still water)
//     hydroLoadsDir   "postProcessing/hydroLoads";
//     segmentVolumes  "constant/segmentVolumes";   // required by scenarios with fluid yes
//     armLength       0.56;                   // m, for %BW*AL (default: shoulder to wrist)
//     scenarios                               // default: the three below
//     {
//         waterSupine  { gravity (-9.81 0 0); fluid yes; }   // lying face up: down is -X
//         waterSitting { gravity (0 -9.81 0); fluid yes; }   // upright: supine turned 90 deg
//         land         { gravity (0 -9.81 0); fluid no; }    // no water load, no buoyancy
//     }
#pragma once

#include "inverseDynamics.hpp"
#include "loadNormalisation.hpp"
#include "powerBalance.hpp"
#include "readKinematicsTables.hpp"
#include "segmentEnergy.hpp"
#include "skeleton.hpp"

#include <array>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace aqua
{

inline constexpr int nArmSegments = 3;          // hand, forearm, upperArm (chain order)
inline constexpr std::array<Segment, nArmSegments> armSegments = {Segment::hand, Segment::forearm, Segment::upperArm};
inline constexpr std::array<const char*, nArmSegments> armJointNames = {"wrist", "elbow", "shoulder"};

struct Scenario
{
    std::string name;
    Vector3d gravity = Vector3d(0, -9.81, 0);   // m/s^2, ICS
    bool fluid = true;                          // water loads and buoyancy
};

struct ArmSettings
{
    std::string dictFile;
    double bodyMass = 0;                        // kg
    double fluidDensity = 1000;                 // kg/m^3
    bool fluidLoads = true;                     // read hydroLoads tables
    std::filesystem::path hydroLoadsDir;
    std::filesystem::path segmentVolumesFile;
    double armLength = 0;                       // m
    Skeleton skeleton;
    std::vector<Scenario> scenarios;
};

//- Read system/inverseDynamicsDict of caseDir (and constant/skeleton).
ArmSettings readArmSettings(const std::filesystem::path& caseDir);

struct ScenarioResult
{
    Scenario scenario;
    Environment environment;
    LoadScales scales;
    std::vector<std::array<JointLoads, nArmSegments>> joints;      // per frame, per joint
    std::vector<std::array<double, nArmSegments>> jointPower;      // W, per frame, per joint
    std::vector<std::array<Vector3d, nArmSegments>> jointOmega;    // rad/s, ICS
    std::vector<PowerBalance> balance;                             // per frame
    std::vector<Energy> energy;                                    // J, per frame (the arm)
};

struct ArmAnalysis
{
    ArmSettings settings;
    std::optional<ChainModel> model;
    std::vector<double> time;                                      // s, the frames analysed
    std::vector<std::array<BodyMotion, nArmSegments + 1>> motion;  // per frame: arm, thorax
    std::vector<std::array<Wrench, nArmSegments>> fluid;           // N, N m about the ICS origin
    std::vector<std::array<double, nArmSegments>> waterPower;      // W
    std::vector<ScenarioResult> scenarios;
};

//- The chain of the settings (inertia scaled, volumes and centres of buoyancy placed).
ChainModel armChainModel(const ArmSettings& settings, const std::filesystem::path& caseDir, std::ostream& log);

//- Everything: read the case, run every scenario over every frame.
ArmAnalysis analyseArm(const std::filesystem::path& caseDir, std::ostream& log);

//- postProcessing/inverseDynamics/<scenario>/<joint>.dat and .sto, written atomically.
void writeInverseDynamics(const ArmAnalysis& analysis, const std::filesystem::path& outDir, std::ostream& log);

} // namespace aqua
