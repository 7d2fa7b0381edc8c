// The jointWork step of a case (issue 7; METHOD.md section 7): joint power, work, 3D angle,
// energies, power balance and the water/land comparison, per cycle and as mean +- SD, from the
// same analysis inverseDynamics runs (armInverseDynamics.hpp: system/inverseDynamicsDict).
//
// Per scenario and frame: joint angular velocity omega_j = omega_distal - omega_proximal (ICS),
// power P_j = M_j . omega_j, the 3D angle theta_j = atan2(|M x omega|, M . omega), the arm's
// energy E (kinetic + gravity - buoyancy), its exact rate dE/dt, the power balance residual
// (powerBalance.hpp). Per cycle: W+ and W- per joint (J, J/kg), mean powers P+ = W+/T and
// P- = W-/T (W/kg), totals and each joint's share of the total W+ (%); the fractions of the
// cycle in propulsion (theta < 60), stabilisation (60-120) and resistance (>= 120); internal work
// W_int = sum |E_k - E_k-1| over 101 time-normalised samples; MMEE = integral of
// (sum_j |P_j| + |F_S . v_S|) dt; W_ext = - integral of sum_s P_water,s dt (the work the arm
// does on the water; 0 on land); W_extra = MMEE - W_ext; the largest |residual| over the cycle
// relative to the largest |supplied power|. Across scenarios: W_rel = 100 W+_water / W+_land
// (per joint and total; a scenario named land, or the first without fluid, is "land"). For
// ballasted tasks: over each cycle the vertical impulse of the water on both arms,
// I = 2 integral f_v dt (f_v: the arm segments' water force along -gravity), against
// (m_ballast |g| - netBuoyancy) T; the gap is 100 (I - that) / that (%).
//
// system/jointWorkDict (doc/jointWork.md):
//     cycles
//     {
//         method  period;                 // period | analytic | times | marker
//         period  2;  start 0;            // period: s (start default: the first frame)
//         // analytic: the scaption period of system/kinematicsDict, from t = 0
//         // times (0 2 4 6);             // times: cycle boundaries (s)
//         // marker M3; component y;      // marker: upward crossings of the mean of that
//         //                              // coordinate of constant/kinematics/landmarks.dat
//     }
//     ballast { mass 2; netBuoyancy 15; }  // optional: kg, N (body buoyancy minus weight)
//     normalisedPoints 101;                // points of the 0-100 % curves
//     plots yes;                           // PNG plots with gnuplot (skipped, said so, if absent)
#pragma once

#include "armInverseDynamics.hpp"
#include "cycles.hpp"
#include "momentVelocityAngle.hpp"
#include "work.hpp"

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace aqua
{

struct JointWorkSettings
{
    std::string dictFile;
    std::string cycleMethod;                    // period analytic times marker
    std::vector<Cycle> cycles;
    std::optional<double> ballastMass;          // kg
    double netBuoyancy = 0;                     // N
    int normalisedPoints = 101;
    bool plots = true;
};

//- Read system/jointWorkDict; the cycles are resolved against the analysed times.
JointWorkSettings readJointWorkSettings(const std::filesystem::path& caseDir, const std::vector<double>& time);

//- The results of one cycle of one scenario.
struct CycleResult
{
    Cycle cycle;
    std::array<Work, nArmSegments> work;                // J
    std::array<Work, nArmSegments> workPerKg;           // J/kg, W/kg
    Work total;                                         // J/kg
    std::array<double, nArmSegments> share{};           // % of total W+
    std::array<AngleShares, nArmSegments> angle;
    double internalWork = 0;                            // J
    double mmee = 0;                                    // J
    double externalWork = 0;                            // J
    double extraWork = 0;                               // J
    double residual = 0;                                // max |residual| / max |supplied|
    double impulse = 0;                                 // N s: 2 integral f_v dt
    double impulseGap = 0;                              // % (ballast only)
};

struct ScenarioWork
{
    std::string name;
    bool fluid = false;
    std::vector<CycleResult> cycles;
    std::array<std::vector<double>, nArmSegments> theta;    // deg, per frame
    std::vector<double> residual;                           // W, per frame
    std::vector<double> energy;                             // J, per frame
    std::vector<double> energyRate;                         // W, per frame
};

struct JointWorkResult
{
    JointWorkSettings settings;
    std::vector<ScenarioWork> scenarios;
    //- W_rel (%) per water scenario: per joint, then the total (NaN without a land scenario).
    std::vector<std::array<double, nArmSegments + 1>> relativeWork;
};

JointWorkResult computeJointWork(const ArmAnalysis& analysis, const JointWorkSettings& settings);

//- postProcessing/jointWork/: <scenario>/timeSeries.dat, cycles.dat, normalised.dat, summary.dat
//  (also printed to log), and PNG plots when gnuplot is there.
void writeJointWork
(
    const ArmAnalysis& analysis,
    const JointWorkResult& result,
    const std::filesystem::path& outDir,
    std::ostream& log
);

} // namespace aqua
