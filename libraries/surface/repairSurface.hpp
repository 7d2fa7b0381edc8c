// Repair of a scanned surface with CGAL's Polygon Mesh Processing, reporting every action:
//  1. merge duplicate points (closer than `mergeDistance`; exact duplicates when 0),
//  2. drop degenerate triangles (repeated corners, zero area) and duplicate triangles,
//  3. orient the soup consistently (PMP::orient_polygon_soup) and build a halfedge mesh,
//  4. keep the largest connected component (the body; scanner debris goes),
//  5. fill holes of up to `maxHoleEdges` edges (PMP::triangulate_and_refine_hole),
//  6. orient outward (PMP::is_outward_oriented),
//  7. isotropic remeshing to `targetEdgeLength`, then finer in each region box
//     (PMP::isotropic_remeshing, Botsch & Kobbelt 2004),
//  8. refuse self-intersections (PMP::self_intersections).
// A surface that is still not closed and manifold after this is a FatalIOError naming the
// file, the defect (holes too large, non-manifold edges, self-intersections) and where it is.
#pragma once

#include "triSurface.hpp"

#include <iosfwd>
#include <string>
#include <vector>

namespace aqua
{

struct RepairSettings
{
    double mergeDistance = 0;           // m; 0: exact duplicates only
    label maxHoleEdges = 200;           // larger holes are an error
    bool keepLargestComponent = true;
    double targetEdgeLength = 0;        // m; 0: no remeshing
    int remeshIterations = 3;

    struct Region
    {
        std::string name;
        BoundBox box;                   // m
        double edgeLength = 0;          // m
    };
    std::vector<Region> regions;
};

//- The repaired, closed, manifold, outward-oriented surface. `source` names the input file
//  (for messages); every action is written to `log`.
TriSurface repairSurface(const TriSurface& soup, const RepairSettings& settings,
                         const std::string& source, std::ostream& log);

} // namespace aqua
