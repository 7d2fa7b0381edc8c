// dynamicFvMesh skinnedMotion as a MeshMotion of the finite-volume library (meshMotion.hpp):
// the factory that pisoFoamLike and mapCaseFields register, so that both place a case's
// points from its constant/motion/ and constant/skinWeights (SkinnedMotion) the same way.
//
//     aqua::PisoSolver solver(runTime, log, aqua::skinnedMotionFactories());
//     auto motion = aqua::readMeshMotion(caseDir, mesh, aqua::skinnedMotionFactories());
#pragma once

#include "meshMotion.hpp"

namespace aqua
{

//- A SkinnedMotion of the case `caseDir` for `mesh` (in a parallel run the process's points,
//  picked by `addressing`). A point count that does not match the mesh is a FatalIOError at
//  the dictionary's dynamicFvMesh entry.
std::unique_ptr<MeshMotion> makeSkinnedMeshMotion
(
    const Dictionary& dynamicMeshDict,
    const std::filesystem::path& caseDir,
    const PolyMesh& mesh,
    const ProcAddressing& addressing
);

//- {{"skinnedMotion", makeSkinnedMeshMotion}}
MeshMotionFactories skinnedMotionFactories();

} // namespace aqua
