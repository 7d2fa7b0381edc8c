// The water's loads on each body patch and on the whole body (METHOD.md section 5; issue 7):
// pressure, viscous and total force, moments, centre of pressure and the power the water
// delivers, in the ICS and, for a patch named after a segment (segmentName()) when
// constant/kinematics exists, in that segment's frame. One code path serves pisoFoamLike's
// `hydroLoads` function object (every time step) and the standalone hydroLoads utility
// (written times), so both agree exactly at written times.
//
// Per patch, over its faces i (face centre r_i, face-area vector S_i out of the fluid, boundary
// velocity U_i, which on a moving wall is the wall's velocity):
//     f_i = f_p,i + f_v,i               as OpenFOAM's forces (patchForces.hpp), N
//     F   = sum f_i,   M_0 = sum r_i x f_i                    (about the ICS origin)
//     M_P = M_0 - P x F                                       (about a point P: CofR, the
//                                                              segment frame's origin o)
//     P_water = sum f_i . U_i                                  (W; the power the water delivers)
//     c = sum |S_i| r_i / sum |S_i|                            (the patch's area centroid)
//     line of action: r(l) = F x M_0 / |F|^2 + l F; the centre of pressure is its point nearest
//     to c (NaN when F = 0). The wrench (F, M_0) is what inverse dynamics uses.
// In the segment frame M_0s = [R o; 0 1] at the same time (readKinematicsTables.hpp,
// interpolated): F_s = R^T F, M_s = R^T M_o, r_s = R^T (r - o). The power is frame-free (it
// uses the velocities in the ICS).
//
// Settings (a function object entry of controlDict's functions, or system/hydroLoadsDict):
//     patches  (thorax upperArm forearm hand);  // default: every wall patch
//     body     yes;                // also the sum over the patches, as body.dat (default yes)
//     rho      rhoInf;             // with rhoInf 1000; or leave rho out to take rho from
//     rhoInf   1000;               //   constant/transportProperties (kg/m^3)
//     pRef     0;                  // m^2/s^2 (kinematic), default 0
//     CofR     (0 0 0);            // m: the point of the momentCofR columns (default origin)
//     kinematics constant/kinematics;   // default; segment frames when the folder exists
//
// Table (doc/caseFiles.md): postProcessing/<name>/<startTime>/<patch>.dat, tab-separated, '#'
// header lines, the last naming every column with its unit; see hydroLoadsColumns().
#pragma once

#include "patchForces.hpp"
#include "readKinematicsTables.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace aqua
{

struct HydroLoadsSettings
{
    std::vector<std::string> patches;           // empty: every wall patch
    SourceLocation patchesWhere;                // the patches entry, for messages
    bool body = true;                           // also the whole body
    ForceSettings force;                        // rho (kg/m^3), nu (m^2/s), pRef, CofR (m)
    std::optional<SegmentKinematics> kinematics;
    std::string kinematicsDir;                  // where they were read, for the header
};

//- Read the settings from `dict` (see above). nu (m^2/s) and rho come from
//  constant/transportProperties when the dictionary does not give rho.
HydroLoadsSettings readHydroLoadsSettings(const Dictionary& dict, const std::filesystem::path& caseDir);

//- The patches the settings select on `mesh` (wall patches when none are named); an unknown
//  patch is a FatalIOError on the patches entry, listing the mesh's patches.
std::vector<std::string> hydroLoadsPatches(const HydroLoadsSettings& settings, const FvMesh& mesh);

//- The loads on one patch (or the body) at one time.
struct HydroLoads
{
    std::string name;                           // the patch, or "body"
    Vector pressureForce;                       // N, ICS
    Vector viscousForce;                        // N, ICS
    Vector pressureMoment;                      // N m about the ICS origin
    Vector viscousMoment;                       // N m about the ICS origin
    double power = 0;                           // W
    double area = 0;                            // m^2
    Vector centroid;                            // m, ICS
    bool hasFrame = false;                      // a segment frame at this time
    Eigen::Matrix4d frame = Eigen::Matrix4d::Identity();   // M_0s (m)

    Vector force() const { return pressureForce + viscousForce; }
    Vector moment() const { return pressureMoment + viscousMoment; }
    //- The moment about `point` (m), N m.
    Vector momentAbout(const Vector& point) const { return moment() - cross(point, force()); }
    //- The point of the line of action nearest the centroid (m); NaN when the force is zero.
    Vector centreOfPressure() const;
};

//- The loads on each selected patch, then the body if settings.body, at `time` (s).
std::vector<HydroLoads> computeHydroLoads
(
    const VolVectorField& U,
    const VolScalarField& p,
    const std::vector<std::string>& patches,
    const HydroLoadsSettings& settings,
    double time
);

//- The column names (with units) of a table for `loads` (time first).
std::vector<std::string> hydroLoadsColumns(const HydroLoads& loads);

//- The header lines of a table ('#' lines, the last naming the columns, each ending in '\n').
std::string hydroLoadsHeader(const HydroLoads& loads, const HydroLoadsSettings& settings, const std::string& source);

//- One row (with '\n').
std::string hydroLoadsRow(double time, const HydroLoads& loads, const HydroLoadsSettings& settings);

//- rho from constant/transportProperties (kg/m^3; plain or dimensioned), or a FatalIOError
//  saying where rho may be given.
double transportDensity(const std::filesystem::path& caseDir);

//- nu from constant/transportProperties (m^2/s).
double transportViscosity(const std::filesystem::path& caseDir);

} // namespace aqua

namespace aqua
{

struct Instant;

//- The settings of the standalone utility: system/hydroLoadsDict if it exists, else the first
//  function object of type hydroLoads in system/controlDict, else the defaults; `source` says
//  which.
HydroLoadsSettings readStandaloneHydroLoadsSettings(const std::filesystem::path& caseDir, std::string& source);

//- The standalone utility: the loads at each of `times` (time folders of caseDir holding U and
//  p), one row per time, written atomically into outDir/<times.front()>/<patch>.dat.
void writeHydroLoads
(
    const std::filesystem::path& caseDir,
    const std::vector<Instant>& times,
    const std::filesystem::path& outDir,
    std::ostream& log
);

} // namespace aqua
