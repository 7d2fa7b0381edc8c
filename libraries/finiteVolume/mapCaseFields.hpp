// The fields of a source case at one time mapped onto a target case's mesh (mapFields.hpp),
// written as a new time folder of the target: the mapCaseFields utility.
//
//  - Source: <source>/<time>/ with the mesh of <source>/constant/polyMesh, its points
//    replaced by <source>/<time>/polyMesh/points when the source mesh moves.
//  - Target mesh: <target>/constant/polyMesh, its points replaced by
//    <target>/<output time>/polyMesh/points when that file exists (kept in the output);
//    otherwise, when the target's constant/dynamicMeshDict moves its mesh (meshMotion.hpp,
//    with `motionFactories` for motions outside this library, such as skinnedMotion), by
//    its motion's points at the output time, which are written with the fields: the
//    solver continuing from that time starts on the mesh the fields were mapped to.
//  - Boundary conditions: the target's field files in <target>/<boundaryTime>/ (default 0),
//    as OpenFOAM's mapFields keeps the target's boundaryField: a field missing there is not
//    mapped (named in the log), or an error when it was asked for by name.
//  - With U mapped, phi is interpolate(U) . Sf projected to zero divergence (projectFlux) with
//    p's boundary types, the target's fvSchemes and its fvSolution's pcorr (or p) solver at a
//    tight tolerance. The face velocity Uf of a moving mesh is not mapped: the solver builds
//    it from U with its own wall motion.
//  - The output folder <target>/<outputTime>/ (default: the source time's name) is written
//    atomically; a field file that would be replaced there, or an output folder equal to the
//    boundaryTime folder, is an error unless `overwrite`.
// Source and target must have the same patch names (the same domain meshed twice).
#pragma once

#include "fluxProjection.hpp"
#include "mapFields.hpp"
#include "meshMotion.hpp"

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace aqua
{

struct MapCaseFieldsOptions
{
    std::filesystem::path sourceCase;
    std::filesystem::path targetCase;
    std::string sourceTime;             // a time folder's name or value; empty: the latest
    std::string outputTime;             // empty: the source time's name
    std::string boundaryTime = "0";     // the target folder holding the boundary conditions
    std::vector<std::string> fields;    // empty: every vol field of the source time also in boundaryTime
    MapOrder order = MapOrder::second;
    bool overwrite = false;
    double fluxTolerance = 1e-12;       // the pcorr solver's tolerance (relTol 0)
    MeshMotionFactories motionFactories; // dynamicFvMesh choices beyond finiteVolume's own
};

struct MapCaseFieldsResult
{
    std::filesystem::path outputDir;
    std::vector<std::string> mapped;    // the fields written (phi included)
    bool pointsPlaced = false;          // the target's points placed by its motion and written
    CellAddressing addressing;
    bool fluxProjected = false;
    FluxProjection flux;                // when fluxProjected
};

MapCaseFieldsResult mapCaseFields(const MapCaseFieldsOptions& options, std::ostream& log);

} // namespace aqua
