// computeSkinWeights: the weights of every mesh point over the world and the body segments
// (constant/skinWeights), from the body patches of constant/polyMesh and constant/skeleton:
// thesis Algorithm 1 on the body surface, optional cotangent diffusion, harmonic extension to
// the volume (libraries/skinning/computeSkinWeights.hpp; doc/computeSkinWeights.md).
//
// Sample runs:
//     computeSkinWeights -case tutorials/swimming/scaption
//     computeSkinWeights -case myCase          (system/skinWeightsDict optional)
#include "argList.hpp"
#include "computeSkinWeights.hpp"
#include "dictionaryIO.hpp"
#include "progress.hpp"

#include <filesystem>
#include <iostream>

int main(int argc, char* argv[])
{
    return aqua::runApplication([&]
    {
        aqua::ArgList args
        (
            "computeSkinWeights",
            "Writes constant/skinWeights: the weights of every point of constant/polyMesh over the world and the "
            "segments (thorax upperArm forearm hand), from the segment patches and constant/skeleton. "
            "system/skinWeightsDict (optional): segmentPatches { thorax (names); ... }; limitAngle (deg, 20); "
            "blendRadius (m, 0.12); diffusion { length (m, 0 = off); steps (1); }; freePatches (names)."
        );
        if (!args.parse(argc, argv)) return 0;
        args.printBanner(std::cout);
        const std::filesystem::path& caseDir = args.caseDir();

        const aqua::PolyMesh mesh = aqua::PolyMesh::read(caseDir / "constant/polyMesh");
        std::cout << "Mesh: " << mesh.nPoints() << " points, " << mesh.nCells() << " cells\n";
        const auto dictFile = caseDir / "system/skinWeightsDict";
        const aqua::Dictionary dict = std::filesystem::exists(dictFile)
            ? aqua::readDictionary(dictFile, caseDir) : aqua::Dictionary("skinWeightsDict");
        const aqua::SkinWeightSettings settings = aqua::readSkinWeightSettings(dict, mesh);
        settings.print(std::cout);
        const aqua::Skeleton skeleton = aqua::readSkeleton(aqua::readDictionary(caseDir / "constant/skeleton", caseDir));

        aqua::Progress timer(std::cout, "computeSkinWeights", 1e9);
        const aqua::SkinWeights weights = aqua::computeSkinWeights(mesh, skeleton, settings, std::cout);
        aqua::writeSkinWeights(caseDir / "constant/skinWeights", weights);
        std::cout << "Wrote " << (caseDir / "constant/skinWeights").string() << " (" << weights.nPoints() << " points, "
                  << weights.nInfluences() << " influences) in " << timer.elapsed() << " s\n\nEnd\n";
        return 0;
    });
}
