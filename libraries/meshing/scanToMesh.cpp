#include "scanToMesh.hpp"

#include "atomicWrite.hpp"
#include "bodySegments.hpp"
#include "dictionaryIO.hpp"
#include "improveNonOrthogonality.hpp"
#include "thinCells.hpp"
#include "meshCheck.hpp"
#include "readSurface.hpp"
#include "renumber.hpp"
#include "tetMesh.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <ostream>
#include <sstream>

namespace aqua
{

namespace
{

const std::vector<std::string>& sideNames()
{
    static const std::vector<std::string> names{"xMin", "xMax", "yMin", "yMax", "zMin", "zMax"};
    return names;
}

double positive(const Dictionary& d, const char* key, double deflt)
{
    const double v = d.getOrDefault<double>(key, deflt);
    if (!(v > 0)) d.lookupEntry(key).fail(std::string(key) + " must be positive");
    return v;
}

double nonNegative(const Dictionary& d, const char* key, double deflt)
{
    const double v = d.getOrDefault<double>(key, deflt);
    if (!(v >= 0)) d.lookupEntry(key).fail(std::string(key) + " must not be negative");
    return v;
}

BoundBox readBox(const Dictionary& d)
{
    BoundBox b;
    b.min = d.get<Vector>("min");
    b.max = d.get<Vector>("max");
    for (int k = 0; k < 3; ++k)
    {
        if (!(b.max[k] > b.min[k])) d.lookupEntry("max").fail("max must exceed min in every direction");
    }
    return b;
}

std::string str(const Vector& v)
{
    std::ostringstream os;
    os << '(' << v.x << ' ' << v.y << ' ' << v.z << ')';
    return os.str();
}

} // namespace

ScanToMeshSettings readScanToMeshDict(const Dictionary& dict, const std::filesystem::path& caseDir)
{
    ScanToMeshSettings s;
    const std::filesystem::path file = dict.get<std::string>("surface");
    s.surfaceFile = file.is_absolute() ? file : caseDir / file;
    s.lengthScale = lengthUnitScale(dict.lookupEntry("lengthUnit"));
    if (dict.found("skeleton"))
    {
        const std::filesystem::path sk = dict.get<std::string>("skeleton");
        s.skeletonFile = sk.is_absolute() ? sk : caseDir / sk;
    }
    s.bodyPatchType = dict.getChoiceOrDefault("bodyPatchType", {"wall", "patch"}, "wall");

    const Dictionary repair = dict.subOrEmptyDict("repair");
    s.repair.mergeDistance = nonNegative(repair, "mergeDistance", 0);
    const auto maxHole = repair.getOrDefault<std::int64_t>("maxHoleEdges", 200);
    if (maxHole < 0) repair.lookupEntry("maxHoleEdges").fail("maxHoleEdges must not be negative");
    s.repair.maxHoleEdges = label(maxHole);
    s.repair.keepLargestComponent = repair.getOrDefault<bool>("keepLargestComponent", true);
    s.repair.targetEdgeLength = nonNegative(repair, "targetEdgeLength", 0);
    const int iterations = repair.getOrDefault<int>("iterations", 3);
    if (iterations < 1 || iterations > 100) repair.lookupEntry("iterations").fail("iterations must be between 1 and 100");
    s.repair.remeshIterations = iterations;
    if (const Dictionary* regions = repair.findDict("regions"))
    {
        if (s.repair.targetEdgeLength == 0 && !regions->empty())
        {
            regions->fail("Regions refine the remeshing: set targetEdgeLength too", "targetEdgeLength");
        }
        for (const auto& e : regions->entries())
        {
            if (!e.isDict()) e.fail("Region " + e.keyword() + " must be a dictionary { min (...); max (...); edgeLength ...; }");
            s.repair.regions.push_back({e.keyword(), readBox(e.dict()), positive(e.dict(), "edgeLength", 1)});
        }
    }

    const Dictionary domain = dict.subOrEmptyDict("domain");
    if (domain.found("min") || domain.found("max"))
    {
        s.domainBox = readBox(domain);
    }
    else
    {
        s.domainSize = domain.getOrDefault<Vector>("size", Vector{3, 3, 3});
        for (int k = 0; k < 3; ++k)
        {
            if (!(s.domainSize[k] > 0)) domain.lookupEntry("size").fail("size must be positive in every direction");
        }
        if (domain.found("centre")) s.domainCentre = domain.get<Vector>("centre");
    }
    if (const Dictionary* patches = domain.findDict("patches"))
    {
        std::vector<bool> assigned(6, false);
        for (const auto& e : patches->entries())
        {
            if (!e.isDict()) e.fail("Patch " + e.keyword() + " must be a dictionary { type ...; sides (...); }");
            const Dictionary& p = e.dict();
            const std::string type = p.getChoice("type", {"patch", "wall", "symmetryPlane", "symmetry"});
            for (const auto& side : p.get<std::vector<std::string>>("sides"))
            {
                const auto it = std::find(sideNames().begin(), sideNames().end(), side);
                if (it == sideNames().end()) p.lookupEntry("sides").fail("Unknown side " + side, sideNames());
                const std::size_t i = std::size_t(it - sideNames().begin());
                if (assigned[i]) p.lookupEntry("sides").fail("Side " + side + " is in two patches");
                assigned[i] = true;
                s.sides[i] = {e.keyword(), type};
            }
        }
        for (std::size_t i = 0; i < 6; ++i)
        {
            if (!assigned[i]) patches->fail("Side " + sideNames()[i] + " is in no patch (every side needs one)", sideNames()[i]);
        }
    }

    const Dictionary mesh = dict.subOrEmptyDict("mesh");
    TetMeshSettings& m = s.mesh;
    m.bodySize = positive(mesh, "bodySize", 0.03);
    m.farSize = positive(mesh, "farSize", 0.4);
    if (m.farSize < m.bodySize) mesh.lookupEntry("farSize").fail("farSize must not be smaller than bodySize");
    m.gradation = positive(mesh, "gradation", 0.3);
    m.thicknessCells = positive(mesh, "thicknessCells", 2);
    m.facetDistance = nonNegative(mesh, "facetDistance", 0);
    m.facetAngle = positive(mesh, "facetAngle", 25);
    if (m.facetAngle > 30) mesh.lookupEntry("facetAngle").fail("facetAngle above 30 degrees may not terminate (Mesh_3)");
    m.cellRadiusEdgeRatio = positive(mesh, "cellRadiusEdgeRatio", 2.5);
    if (m.cellRadiusEdgeRatio < 2) mesh.lookupEntry("cellRadiusEdgeRatio").fail("cellRadiusEdgeRatio below 2 may not terminate (Mesh_3)");
    m.optimisationTime = nonNegative(mesh, "optimisationTime", 0);
    m.featureAngle = positive(mesh, "featureAngle", 60);
    m.sliverBound = nonNegative(mesh, "sliverBound", 0);
    s.targetNonOrthogonality = positive(mesh, "targetNonOrthogonality", 60);
    if (s.targetNonOrthogonality >= 90) mesh.lookupEntry("targetNonOrthogonality").fail("targetNonOrthogonality must be below 90 degrees");
    s.improveSweeps = mesh.getOrDefault<int>("improveSweeps", 20);
    if (s.improveSweeps < 0) mesh.lookupEntry("improveSweeps").fail("improveSweeps must not be negative");
    s.minThicknessRatio = nonNegative(mesh, "minThicknessRatio", 0.1);
    if (s.minThicknessRatio >= 1) mesh.lookupEntry("minThicknessRatio").fail("minThicknessRatio must be below 1 (0: merge no cell)");
    if (m.sliverBound >= 60) mesh.lookupEntry("sliverBound").fail("sliverBound must be below 60 degrees");
    if (mesh.found("optimisation"))
    {
        m.odt = m.perturb = m.exude = false;
        const Entry& e = mesh.lookupEntry("optimisation");
        for (const auto& o : e.get<std::vector<std::string>>())
        {
            if (o == "odt") m.odt = true;
            else if (o == "lloyd") m.lloyd = true;
            else if (o == "perturb") m.perturb = true;
            else if (o == "exude") m.exude = true;
            else e.fail("Unknown optimisation \"" + o + "\"", {"odt", "lloyd", "perturb", "exude"});
        }
    }
    if (const Dictionary* boxes = mesh.findDict("refinementBoxes"))
    {
        for (const auto& e : boxes->entries())
        {
            if (!e.isDict()) e.fail("Refinement box " + e.keyword() + " must be a dictionary { min (...); max (...); size ...; }");
            m.refinements.push_back({e.keyword(), readBox(e.dict()), positive(e.dict(), "size", 1)});
        }
    }
    return s;
}

PolyMesh polyMeshOfFluid(const TetMesh& tets, const BoundBox& domain,
                         const std::array<ScanToMeshSettings::Side, 6>& sides,
                         const std::vector<std::string>& bodyPatches, const std::string& bodyPatchType,
                         const std::function<int(const Vector&)>& bodyPatchOf)
{
    std::vector<PolyPatch> patches;
    std::array<label, 6> sidePatch{};
    for (std::size_t i = 0; i < 6; ++i)
    {
        label found = -1;
        for (std::size_t p = 0; p < patches.size(); ++p)
        {
            if (patches[p].name == sides[i].name) found = label(p);
        }
        if (found < 0)
        {
            found = label(patches.size());
            PolyPatch p;
            p.name = sides[i].name;
            p.type = sides[i].type;
            patches.push_back(p);
        }
        sidePatch[i] = found;
    }
    const label firstBody = label(patches.size());
    for (const auto& name : bodyPatches)
    {
        PolyPatch p;
        p.name = name;
        p.type = bodyPatchType;
        patches.push_back(p);
    }
    const double tol = boundaryTolerance(domain);
    const std::vector<Vector>& x = tets.points;
    AQUA_CHECK(tets.onBody.size() == x.size(), "a TetMesh without its body points");
    // A face is a box side's when its three points lie on that side's plane and the body's
    // when they lie on the body; the body's faces alone go to the segments.
    auto classify = [&](const std::array<label, 3>& t) -> label
    {
        const Vector c = (x[t[0]] + x[t[1]] + x[t[2]]) / 3.0;
        for (int k = 0; k < 3; ++k)
        {
            bool onMin = true, onMax = true;
            for (label p : t)
            {
                onMin = onMin && std::abs(x[p][k] - domain.min[k]) < tol;
                onMax = onMax && std::abs(x[p][k] - domain.max[k]) < tol;
            }
            if (onMin) return sidePatch[std::size_t(2 * k)];
            if (onMax) return sidePatch[std::size_t(2 * k + 1)];
        }
        if (!(tets.onBody[t[0]] && tets.onBody[t[1]] && tets.onBody[t[2]]))
        {
            throw FatalError("Boundary face at " + str(c) + " m lies on neither a side of the domain box nor the body: "
                "the volume mesh has a hole or a pocket there");
        }
        return firstBody + bodyPatchOf(c);
    };
    return polyMeshFromTets(tets.points, tets.tets, patches, classify);
}

MeshReport meshReport(const PolyMesh& mesh, const std::vector<std::string>& bodyPatches)
{
    MeshReport r;
    const MeshGeometry geo = mesh.geometry();
    const MeshQuality q = checkMeshQuality(mesh, geo);
    r.nCells = mesh.nCells();
    r.nFaces = mesh.nFaces();
    r.nPoints = mesh.nPoints();
    for (const auto& p : mesh.patches)
    {
        r.patchFaces.emplace_back(p.name, p.size);
        if (std::find(bodyPatches.begin(), bodyPatches.end(), p.name) != bodyPatches.end())
        {
            for (label f = p.start; f < p.start + p.size; ++f) r.bodyArea += mag(geo.faceAreas[std::size_t(f)]);
        }
    }
    r.minVolume = q.minVolume;
    r.maxNonOrth = q.maxNonOrth;
    r.meanNonOrth = q.meanNonOrth;
    r.maxSkewness = q.maxSkewness;
    r.nFailedChecks = q.nFailed();
    double worst = -1;
    for (label f = 0; f < mesh.nInternalFaces(); ++f)
    {
        const Vector d = geo.cellCentres[std::size_t(mesh.neighbour[std::size_t(f)])] - geo.cellCentres[std::size_t(mesh.owner[std::size_t(f)])];
        const Vector& S = geo.faceAreas[std::size_t(f)];
        const double c = dot(d, S) / (mag(d) * mag(S));
        if (worst < 0 || c < worst) { worst = c; r.maxNonOrthAt = geo.faceCentres[std::size_t(f)]; }
        // A cell much smaller than its neighbour (a sliver CGAL left) sets the Courant number
        // of the whole run without failing any of checkMesh's checks.
        const label o = mesh.owner[std::size_t(f)], n = mesh.neighbour[std::size_t(f)];
        const double vo = geo.cellVolumes[std::size_t(o)], vn = geo.cellVolumes[std::size_t(n)];
        const double ratio = std::min(vo, vn) / std::max(vo, vn);
        if (ratio < r.minVolumeRatio)
        {
            r.minVolumeRatio = ratio;
            r.minVolumeRatioAt = geo.cellCentres[std::size_t(vo < vn ? o : n)];
        }
    }
    const std::vector<double> thickness = thicknessRatios(mesh, geo);
    for (std::size_t c = 0; c < thickness.size(); ++c)
    {
        if (thickness[c] < r.minThicknessRatio)
        {
            r.minThicknessRatio = thickness[c];
            r.minThicknessRatioAt = geo.cellCentres[c];
        }
    }
    // Dihedral angles of each tetrahedral cell: between the outward normals of two of its
    // faces, the interior angle is pi minus the angle between them.
    std::vector<std::vector<std::pair<label, bool>>> cellFaces(std::size_t(mesh.nCells()));
    for (label f = 0; f < mesh.nFaces(); ++f)
    {
        cellFaces[std::size_t(mesh.owner[std::size_t(f)])].push_back({f, true});
        if (f < mesh.nInternalFaces()) cellFaces[std::size_t(mesh.neighbour[std::size_t(f)])].push_back({f, false});
    }
    double minDihedral = 180;
    bool anyTet = false;
    for (const auto& faces : cellFaces)
    {
        if (faces.size() != 4) continue;
        anyTet = true;
        for (std::size_t i = 0; i < faces.size(); ++i)
        {
            for (std::size_t j = i + 1; j < faces.size(); ++j)
            {
                Vector a = geo.faceAreas[std::size_t(faces[i].first)], b = geo.faceAreas[std::size_t(faces[j].first)];
                if (!faces[i].second) a = -a;
                if (!faces[j].second) b = -b;
                const double c = std::clamp(dot(a, b) / (mag(a) * mag(b)), -1.0, 1.0);
                const double angle = 180 - std::acos(c) * 180 / std::numbers::pi;
                if (angle < minDihedral)
                {
                    minDihedral = angle;
                    r.minDihedralAt = geo.cellCentres[std::size_t(&faces - cellFaces.data())];
                }
            }
        }
    }
    r.minDihedral = anyTet ? minDihedral : 0;
    return r;
}

void printMeshReport(std::ostream& os, const MeshReport& r)
{
    os << "Mesh report\n"
       << "    cells " << r.nCells << ", faces " << r.nFaces << ", points " << r.nPoints << '\n';
    for (const auto& [name, n] : r.patchFaces) os << "    patch " << std::left << std::setw(10) << name << std::right << ' ' << n << " faces\n";
    os << "    min volume " << r.minVolume << " m^3\n"
       << "    non-orthogonality max " << r.maxNonOrth << " deg (at " << str(r.maxNonOrthAt) << "), mean "
       << r.meanNonOrth << " deg\n"
       << "    max skewness " << r.maxSkewness << '\n'
       << "    min dihedral angle " << r.minDihedral << " deg (at " << str(r.minDihedralAt) << ")\n"
       << "    min volume ratio of neighbours " << r.minVolumeRatio << " (at " << str(r.minVolumeRatioAt) << ")\n"
       << "    min thickness ratio of neighbours " << r.minThicknessRatio << " (at " << str(r.minThicknessRatioAt) << "); "
       << r.nMergedCells << " thin cells merged\n"
       << "    body patches' area " << r.bodyArea << " m^2\n"
       << "    checkMesh checks failed: " << r.nFailedChecks << '\n';
    if (r.minThicknessRatio < 0.05)
    {
        os << "Warning: the cell at " << str(r.minThicknessRatioAt) << " is " << 1 / r.minThicknessRatio
           << " times thinner than a neighbour (volume over face area): its Courant number will be that much larger\n"
              "    than its neighbours'. mesh { minThicknessRatio ...; } merges such cells; remeshing with another\n"
              "    bodySize or box may remove it.\n";
    }
}

namespace
{

std::string reportTable(const MeshReport& r)
{
    std::ostringstream os;
    os << std::setprecision(10)
       << "# scanToMesh: mesh report\n"
       << "# quantity\tvalue\tunit\n"
       << "cells\t" << r.nCells << "\t-\n"
       << "faces\t" << r.nFaces << "\t-\n"
       << "points\t" << r.nPoints << "\t-\n";
    for (const auto& [name, n] : r.patchFaces) os << "faces." << name << '\t' << n << "\t-\n";
    os << "minVolume\t" << r.minVolume << "\tm^3\n"
       << "maxNonOrthogonality\t" << r.maxNonOrth << "\tdeg\n"
       << "meanNonOrthogonality\t" << r.meanNonOrth << "\tdeg\n"
       << "maxSkewness\t" << r.maxSkewness << "\t-\n"
       << "minDihedralAngle\t" << r.minDihedral << "\tdeg\n"
       << "minNeighbourVolumeRatio\t" << r.minVolumeRatio << "\t-\n"
       << "minNeighbourThicknessRatio\t" << r.minThicknessRatio << "\t-\n"
       << "mergedThinCells\t" << r.nMergedCells << "\t-\n"
       << "bodyArea\t" << r.bodyArea << "\tm^2\n"
       << "failedChecks\t" << r.nFailedChecks << "\t-\n";
    return os.str();
}

} // namespace

MeshReport runScanToMesh(const std::filesystem::path& caseDir, const ScanToMeshSettings& s,
                         const WriteOptions& writeOptions, std::ostream& log)
{
    log << "Reading " << s.surfaceFile.string() << " (" << s.lengthScale << " m per unit)\n";
    const TriSurface scan = readSurface(s.surfaceFile, s.lengthScale);
    const TriSurface body = repairSurface(scan, s.repair, s.surfaceFile.string(), log);
    const VolumeIntegrals whole = volumeIntegrals(body);
    log << "Body: volume " << whole.volume << " m^3, centre " << str(whole.centre()) << " m, area "
        << surfaceArea(body) << " m^2\n";

    std::vector<std::string> bodyPatches{"body"};
    std::optional<BodySegments> segments;
    if (!s.skeletonFile.empty())
    {
        const Skeleton skeleton = readSkeleton(readDictionary(s.skeletonFile, caseDir));
        segments.emplace(body, segmentChain(skeleton));
        bodyPatches.clear();
        for (Segment seg : allSegments) bodyPatches.push_back(segmentName(seg));
        for (int k = 0; k < nSegments; ++k)
        {
            const auto& v = segments->segments()[std::size_t(k)];
            log << "    " << std::left << std::setw(9) << bodyPatches[std::size_t(k)] << std::right << " volume "
                << v.volume << " m^3, centre of buoyancy " << str(v.centre()) << " m\n";
        }
        writeSegmentVolumes(caseDir / "constant/segmentVolumes", *segments);
        log << "Wrote " << (caseDir / "constant/segmentVolumes").string() << '\n';
    }

    TetMeshSettings mesh = s.mesh;
    const BoundBox bodyBox = boundBox(body);
    if (s.domainBox)
    {
        mesh.domain = *s.domainBox;
    }
    else
    {
        const Vector c = s.domainCentre ? *s.domainCentre : bodyBox.centre();
        mesh.domain.min = c - 0.5 * s.domainSize;
        mesh.domain.max = c + 0.5 * s.domainSize;
    }
    for (int k = 0; k < 3; ++k)
    {
        if (!(bodyBox.min[k] > mesh.domain.min[k] + mesh.bodySize && bodyBox.max[k] < mesh.domain.max[k] - mesh.bodySize))
        {
            throw FatalError("The body " + str(bodyBox.min) + " - " + str(bodyBox.max) + " m does not fit inside the domain box "
                + str(mesh.domain.min) + " - " + str(mesh.domain.max) + " m with a cell to spare: enlarge domain size or move its centre");
        }
    }
    log << "Domain box " << str(mesh.domain.min) << " - " << str(mesh.domain.max) << " m; body size "
        << mesh.bodySize << " m, far size " << mesh.farSize << " m, gradation " << mesh.gradation << '\n';
    TetMesh tets = tetMeshBoxMinusBody(body, mesh, log);
    if (s.improveSweeps > 0)
    {
        const SurfaceProjection onto(body);
        improveNonOrthogonality(tets, s.targetNonOrthogonality, s.improveSweeps, &onto, log);
    }

    PolyMesh poly = polyMeshOfFluid(tets, mesh.domain, s.sides, bodyPatches, s.bodyPatchType,
        [&](const Vector& x) { return segments ? segments->segmentOf(x) : 0; });
    label nMerged = 0;
    if (s.minThicknessRatio > 0)
    {
        const ThinCellMerge thin = mergeThinCells(poly, s.minThicknessRatio);
        nMerged = thin.nMerged;
        log << "Thin cells (thickness V / sum|S_f| below " << s.minThicknessRatio << " of a neighbour's): "
            << thin.nMerged << " merged into a neighbour";
        if (!thin.mergedAt.empty()) log << " (the first at " << str(thin.mergedAt.front()) << " m)";
        log << "; smallest ratio " << thin.worstRatioBefore << " before, " << thin.worstRatioAfter << " after\n";
        for (const Vector& x : thin.leftAt) log << "Warning: a thin cell at " << str(x) << " m has no neighbour it can merge with\n";
    }
    renumberCells(poly, reverseCuthillMcKee(poly));
    poly.write(caseDir / "constant/polyMesh", writeOptions);
    log << "Wrote " << (caseDir / "constant/polyMesh").string() << '\n';
    writeStl(caseDir / "constant/triSurface/repaired.stl", body);

    MeshReport report = meshReport(poly, bodyPatches);
    report.nMergedCells = nMerged;
    writeMeshReport(caseDir, report, log);
    return report;
}

void writeMeshReport(const std::filesystem::path& caseDir, const MeshReport& report, std::ostream& log)
{
    printMeshReport(log, report);
    writeFileAtomically(caseDir / "postProcessing/scanToMesh/report.dat", reportTable(report));
}

} // namespace aqua
