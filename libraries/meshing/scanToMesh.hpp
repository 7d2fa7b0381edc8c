// scanToMesh's pipeline: a body surface (any format assimp reads, in the declared length
// unit) -> repairSurface() -> segment volumes (constant/segmentVolumes) -> Mesh_3 tetrahedra
// of the domain box minus the body -> polyMesh (box sides named and typed from the
// dictionary, the body split into wall patches thorax, upperArm, forearm, hand by
// bodySegments.hpp), thin cells merged into a neighbour (thinCells.hpp), renumbered by
// reverse Cuthill-McKee -> mesh report. The dictionary,
// system/scanToMeshDict, is documented in doc/scanToMesh.md; readScanToMeshDict() checks
// every keyword (FatalIOError naming the file, line, keyword and valid choices).
#pragma once

#include "polyMesh.hpp"
#include "repairSurface.hpp"
#include "tetMeshBoxMinusBody.hpp"

#include <array>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>

namespace aqua
{

struct ScanToMeshSettings
{
    std::filesystem::path surfaceFile;      // absolute or relative to the case
    double lengthScale = 1;                 // m per unit of the file
    std::filesystem::path skeletonFile;     // empty: one body patch "body", no segment volumes
    std::string bodyPatchType = "wall";
    RepairSettings repair;
    // Domain box: min/max, or size about a centre (default: the body's bounding-box centre).
    std::optional<BoundBox> domainBox;
    Vector domainSize{3, 3, 3};             // m
    std::optional<Vector> domainCentre;     // m
    struct Side { std::string name = "walls"; std::string type = "wall"; };
    std::array<Side, 6> sides;              // xMin xMax yMin yMax zMin zMax
    TetMeshSettings mesh;                   // domain filled in by runScanToMesh
    double targetNonOrthogonality = 60;     // degrees: interior points move to bring faces below
    int improveSweeps = 20;                 // sweeps of improveNonOrthogonality(); 0: none
    double minThicknessRatio = 0.1;         // cells thinner than this times a neighbour are merged (thinCells.hpp); 0: none
};

ScanToMeshSettings readScanToMeshDict(const Dictionary& dict, const std::filesystem::path& caseDir);

//- Quality numbers of the report (checkMesh's definitions, plus tetrahedra dihedral angles).
struct MeshReport
{
    label nCells = 0, nFaces = 0, nPoints = 0;
    std::vector<std::pair<std::string, label>> patchFaces;
    double minVolume = 0;           // m^3
    double maxNonOrth = 0, meanNonOrth = 0;     // degrees
    double maxSkewness = 0;
    double minDihedral = 0;         // degrees, over the tetrahedra (0 without any)
    double minVolumeRatio = 1;      // min over internal faces of V_smaller / V_larger of the two cells
    double minThicknessRatio = 1;   // min over cells of h / (largest h of a neighbour), h = V / sum|S_f|
    label nMergedCells = 0;         // thin cells merged into a neighbour
    Vector maxNonOrthAt, minDihedralAt;         // m, face centre and cell centre where they are
    Vector minVolumeRatioAt;        // m, the centre of the smaller cell
    Vector minThicknessRatioAt;     // m, that cell's centre
    double bodyArea = 0;            // m^2, faces of the body patches
    int nFailedChecks = 0;
};

MeshReport meshReport(const PolyMesh& mesh, const std::vector<std::string>& bodyPatches);

//- Print the report and write postProcessing/scanToMesh/report.dat.
void printMeshReport(std::ostream& os, const MeshReport& report);
void writeMeshReport(const std::filesystem::path& caseDir, const MeshReport& report, std::ostream& log);

//- The polyMesh of tetrahedra with patches: box sides by position, body faces by `bodyPatchOf`.
PolyMesh polyMeshOfFluid(const TetMesh& tets, const BoundBox& domain,
                         const std::array<ScanToMeshSettings::Side, 6>& sides,
                         const std::vector<std::string>& bodyPatches, const std::string& bodyPatchType,
                         const std::function<int(const Vector&)>& bodyPatchOf);

//- Run the whole pipeline on `caseDir`, writing constant/polyMesh, constant/segmentVolumes
//  (with a skeleton), constant/triSurface/repaired.stl and postProcessing/scanToMesh/report.dat.
MeshReport runScanToMesh(const std::filesystem::path& caseDir, const ScanToMeshSettings& settings,
                         const WriteOptions& writeOptions, std::ostream& log);

} // namespace aqua
