// The points file of a polyMesh read alone: a moving mesh's <time>/polyMesh/points, whose
// faces and cells are those of constant/polyMesh.
#pragma once

#include "vector.hpp"

#include <filesystem>
#include <vector>

namespace aqua
{

//- Read a points file (vectorField), ascii or binary; a FatalIOError names file and line.
std::vector<Vector> readPolyMeshPoints(const std::filesystem::path& pointsFile);

} // namespace aqua
