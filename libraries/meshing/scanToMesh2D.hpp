// scanToMesh's 2D mode, for validation cases (Schäfer-Turek's channel): a planar domain (a
// polygon) with holes (polygons or circles) meshed in triangles (triMesh2D.hpp) and extruded
// to one layer of prisms in z, the front and back faces in one patch of type empty, the
// outline's edges in the patches the dictionary names. Dictionary: doc/scanToMesh.md,
// "2D mode" (mode 2D; and a domain2D block).
#pragma once

#include "polyMesh.hpp"
#include "scanToMesh.hpp"
#include "triMesh2D.hpp"

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace aqua
{

struct Domain2DSettings
{
    Outline2 outer;
    std::vector<Outline2> holes;
    std::vector<std::string> patchNames;    // indexed by the outlines' edgePatches
    std::vector<std::string> patchTypes;
    std::string emptyPatch = "frontAndBack";
    double zMin = 0, zMax = 0.01;           // m
    double cellSize = 0.05;                 // m, longest triangle edge
    double minAngle = 25;                   // degrees
};

Domain2DSettings readDomain2D(const Dictionary& domain2D);

//- One layer of prisms over `tri` from zMin to zMax; boundary edges go to the patch of the
//  nearest outline edge.
PolyMesh extrudeTriMesh2D(const TriMesh2D& tri, const Domain2DSettings& settings);

//- system/scanToMeshDict read whole: `mode` (3D, the default, or 2D) and the settings of
//  that mode; every error is a FatalIOError naming file, line and keyword.
struct ScanToMeshInput
{
    bool twoD = false;
    ScanToMeshSettings settings3D;
    Domain2DSettings settings2D;
};

ScanToMeshInput readScanToMeshInput(const Dictionary& scanToMeshDict, const std::filesystem::path& caseDir);

//- Mesh, write constant/polyMesh and the report (postProcessing/scanToMesh/report.dat).
void runScanToMesh2D(const std::filesystem::path& caseDir, const Domain2DSettings& settings,
                     const WriteOptions& writeOptions, std::ostream& log);

} // namespace aqua
