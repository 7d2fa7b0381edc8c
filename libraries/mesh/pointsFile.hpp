// The points file of a polyMesh on its own: a moving mesh's <time>/polyMesh/points, whose
// faces and cells are those of constant/polyMesh.
#pragma once

#include "dictionary.hpp"
#include "vector.hpp"

#include <filesystem>
#include <iosfwd>
#include <span>
#include <vector>

namespace aqua
{

//- Read a points file (vectorField), ascii or binary; a FatalIOError names file and line.
std::vector<Vector> readPolyMeshPoints(const std::filesystem::path& pointsFile);

//- The body of a points file after its header: the count and the list, ascii (opts.precision
//  digits) or binary, as OpenFOAM writes it.
void writePointsList(std::ostream& os, std::span<const Vector> points, const WriteOptions& opts);

} // namespace aqua
