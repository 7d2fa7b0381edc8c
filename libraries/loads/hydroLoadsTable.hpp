// Reading the hydroLoads tables back (postProcessing/hydroLoads/<startTime>/<patch>.dat,
// hydroLoads.hpp; doc/caseFiles.md), for inverse dynamics: the force and the moment about the
// ICS origin per time, and the water's power, found by column name so that added columns do not
// matter; and their values at any time inside the table (linear interpolation).
#pragma once

#include <Eigen/Core>

#include <filesystem>
#include <string>
#include <vector>

namespace aqua
{

struct HydroLoadsTable
{
    std::string file;                       // what was read, for messages
    std::vector<double> time;               // s, increasing
    std::vector<Eigen::Vector3d> force;     // N, ICS
    std::vector<Eigen::Vector3d> moment;    // N m about the ICS origin
    std::vector<double> power;              // W
};

//- One table. A missing column (force.x [N] ... moment.z [N m], power [W]), a short row or a
//  non-number is a FatalIOError naming the file, line and column.
HydroLoadsTable readHydroLoadsTable(const std::filesystem::path& file);

//- The table of `patch` under `dir` (e.g. postProcessing/hydroLoads): the <startTime>/<patch>.dat
//  of every start-time folder, in time order, a later run replacing the rows it repeats
//  (a restart). A FatalIOError if there is none.
HydroLoadsTable readHydroLoads(const std::filesystem::path& dir, const std::string& patch);

struct HydroLoadsSample
{
    Eigen::Vector3d force = Eigen::Vector3d::Zero();    // N
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();   // N m about the ICS origin
    double power = 0;                                   // W
};

//- The loads at time t (s) by linear interpolation; a FatalError outside the table's times
//  (beyond 1e-9 of its duration).
HydroLoadsSample hydroLoadsAt(const HydroLoadsTable& table, double t);

} // namespace aqua
