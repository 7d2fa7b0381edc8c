// The weights of every mesh point over the influences (the fixed world and the body segments):
// constant/skinWeights, written by computeSkinWeights, read by animateBoundary and
// SkinnedMotion.
//
// constant/skinWeights (an OpenFOAM dictionary, ascii):
//
//     FoamFile { version 2.0; format ascii; class dictionary; location "constant"; object skinWeights; }
//     influences  (world thorax upperArm forearm hand);     // column order; world first
//     nPoints     123456;                                   // = points of constant/polyMesh
//     bodyPatches (thorax upperArm forearm hand);           // the patches of the body points
//     bodyPoints  N (i0 i1 ...);        // labels of the points on the body patches (increasing)
//     weights     M (w00 w01 w02 w03 w04  w10 ...);         // M = nPoints * nInfluences,
//                                                           // point i's weights at i*nInf + j
//
// Every row sums to 1 and lies in [0, 1] (checked on reading; a violation beyond 1e-6 is a
// FatalIOError naming the point). The world has weight 0 on the body and 1 on the outer
// domain boundary.
#pragma once

#include "dictionary.hpp"

#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace aqua
{

struct SkinWeights
{
    std::vector<std::string> influences;    // "world" first, then segment names
    std::vector<double> w;                  // nPoints x nInfluences, row-major, dimensionless
    std::vector<char> body;                 // per point: 1 on the body patches
    std::vector<std::string> bodyPatches;   // the patches of the body

    std::size_t nInfluences() const { return influences.size(); }
    std::size_t nPoints() const { return body.size(); }
    std::span<const double> operator[](std::size_t i) const
    {
        return {w.data() + i * nInfluences(), nInfluences()};
    }
    std::span<double> operator[](std::size_t i)
    {
        return {w.data() + i * nInfluences(), nInfluences()};
    }
};

//- Read constant/skinWeights; `nPoints` the mesh's point count (-1: not checked).
SkinWeights readSkinWeights(const std::filesystem::path& file, long nPoints = -1);

//- Write atomically, in the format above.
void writeSkinWeights(const std::filesystem::path& file, const SkinWeights& weights);

} // namespace aqua
