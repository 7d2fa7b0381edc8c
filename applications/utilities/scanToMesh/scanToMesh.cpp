// scanToMesh: from a body surface (a scan in any format assimp reads, or makeMannequin's
// body.stl) to a tetrahedral flow mesh of the domain box minus the body, with one wall patch
// per body segment, the segments' volumes and centres of buoyancy, and a mesh report
// (libraries/meshing/scanToMesh.hpp; every keyword of system/scanToMeshDict in
// doc/scanToMesh.md).
//
// Sample runs:
//     makeMannequin -case tutorials/swimming/scaption && scanToMesh -case tutorials/swimming/scaption
#include "argList.hpp"
#include "dictionaryIO.hpp"
#include "scanToMesh2D.hpp"
#include "time.hpp"

#include <iostream>

int main(int argc, char* argv[])
{
    return aqua::runApplication([&]
    {
        aqua::ArgList args
        (
            "scanToMesh",
            "Repairs the surface of system/scanToMeshDict and meshes the domain box around it in "
            "tetrahedra (CGAL Mesh_3): constant/polyMesh with the box sides' patches and one wall patch "
            "per body segment, constant/segmentVolumes, postProcessing/scanToMesh/report.dat. With "
            "mode 2D: a planar domain with holes in one layer of prisms (validation cases)."
        );
        if (!args.parse(argc, argv)) return 0;
        args.printBanner(std::cout);

        const aqua::Time runTime(args.caseDir());
        const aqua::Dictionary dict = aqua::readDictionary(args.caseDir() / "system/scanToMeshDict", args.caseDir());
        const aqua::ScanToMeshInput input = aqua::readScanToMeshInput(dict, args.caseDir());
        if (input.twoD) aqua::runScanToMesh2D(args.caseDir(), input.settings2D, runTime.writeOptions(), std::cout);
        else aqua::runScanToMesh(args.caseDir(), input.settings3D, runTime.writeOptions(), std::cout);
        std::cout << "\nEnd\n";
        return 0;
    });
}
