// pisoFoamLike: transient incompressible laminar flow by the PISO algorithm. Runs an
// OpenFOAM icoFoam or laminar pisoFoam case directory unchanged (constant/polyMesh,
// transportProperties, optional turbulenceProperties; system/controlDict, fvSchemes,
// fvSolution with solvers and PISO; 0/U and 0/p) and writes time folders (U, p, phi) as
// controlDict says. `startFrom latestTime` continues a stopped run. The forces, forceCoeffs
// and patchProbes function objects of controlDict write their tables every step.
// constant/dynamicMeshDict moves the mesh (doc/dynamicMeshDict.md): OpenFOAM's solidBody
// motions, or skinnedMotion (constant/motion/ and constant/skinWeights, libraries/skinning).
// With -parallel, under mpirun, each process runs one subdomain of a case split by
// decomposeCase (processorN/), process 0 writing the log (doc/parallel.md); a moving mesh
// moves every subdomain, skinnedMotion placing each process's points from the case's
// constant/motion and constant/skinWeights.
//
// Sample runs:
//     pisoFoamLike -case tutorials/validation/cavity
//     pisoFoamLike -case myCase > log.pisoFoamLike
//     decomposeCase -case myCase && mpirun -np 2 pisoFoamLike -parallel -case myCase && reconstructCase -case myCase
#include "argList.hpp"
#include "functionObjects.hpp"
#include "pisoSolver.hpp"
#include "pstream.hpp"
#include "skinnedMeshMotion.hpp"

#include <iostream>
#include <malloc.h>

int main(int argc, char* argv[])
{
    return aqua::runApplication([&]
    {
        aqua::ArgList args
        (
            "pisoFoamLike",
            "Transient solver for incompressible, laminar flow of Newtonian fluids using the PISO "
            "algorithm; runs OpenFOAM icoFoam and laminar pisoFoam cases as they are."
        );
        args.addParallelOption();
        if (!args.parse(argc, argv)) return 0;
        // In a parallel run process 0 writes the log; the others' is discarded.
        std::ostream noLog(nullptr);
        std::ostream& log = aqua::Pstream::master() ? std::cout : noLog;
        args.printBanner(log);

        // The solver allocates and frees field-sized work arrays every step: keep freed memory
        // in the heap instead of returning it to the system, which costs a page fault per page
        // on the next step (a quarter of the run time on a 64k-cell case).
        mallopt(M_MMAP_THRESHOLD, 1 << 30);
        mallopt(M_TRIM_THRESHOLD, 1 << 30);

        aqua::Time runTime(args.caseDir(), args.localCaseDir(), log);
        aqua::PisoSolver solver(runTime, log, aqua::skinnedMotionFactories());
        aqua::FunctionObjectList functions(runTime.controlDict(), args.caseDir(), runTime.timeName(), solver.nu(), log);
        solver.run([&] { functions.execute(runTime.value(), solver.U(), solver.p()); });
        return 0;
    });
}
