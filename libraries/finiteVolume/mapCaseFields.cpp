#include "mapCaseFields.hpp"

#include "caseFormat.hpp"
#include "dictionaryIO.hpp"
#include "pointsFile.hpp"
#include "time.hpp"

#include <algorithm>
#include <optional>
#include <ostream>
#include <set>

namespace aqua
{

namespace fs = std::filesystem;

namespace
{

const SourceLocation commandLine{"command line", 0, 0};

Instant findSourceTime(const fs::path& caseDir, const std::string& name)
{
    const std::vector<Instant> times = findTimes(caseDir);
    if (times.empty()) throw FatalError("The source case " + caseDir.string() + " has no time folders");
    if (name.empty()) return times.back();
    for (const auto& t : times) if (t.name == name) return t;
    if (const auto v = readTimeName(name))
    {
        for (const auto& t : times) if (t.equal(*v)) return t;
    }
    std::vector<std::string> names;
    for (const auto& t : times) names.push_back(t.name);
    throw FatalIOError("Time " + name + " not found in the source case " + caseDir.string(), commandLine, "-sourceTime", names);
}

//- constant/polyMesh with the points of <timeDir>/polyMesh/points if the mesh moves.
PolyMesh readMeshAt(const fs::path& caseDir, const fs::path& timeDir, std::ostream& log)
{
    PolyMesh mesh = PolyMesh::read(caseDir / "constant/polyMesh");
    const fs::path pointsFile = timeDir / "polyMesh/points";
    std::error_code ec;
    if (fs::exists(pointsFile, ec))
    {
        std::vector<Vector> points = readPolyMeshPoints(pointsFile);
        if (points.size() != mesh.points.size())
        {
            throw FatalIOError("The moved points have " + std::to_string(points.size()) + " points but constant/polyMesh has "
                               + std::to_string(mesh.points.size()), {pointsFile.string(), 1, 1});
        }
        mesh.points = std::move(points);
        log << "    points of " << pointsFile.string() << '\n';
    }
    return mesh;
}

std::vector<std::string> sortedPatchNames(const PolyMesh& mesh)
{
    std::vector<std::string> names;
    for (const auto& p : mesh.patches) names.push_back(p.name);
    std::sort(names.begin(), names.end());
    return names;
}

std::string joined(const std::vector<std::string>& names)
{
    std::string s = "(";
    for (const auto& n : names) s += (s.size() > 1 ? " " : "") + n;
    return s + ")";
}

template<class Type>
VolField<Type> mapField
(
    const std::string& name,
    const FvMesh& source,
    const fs::path& sourceDir,
    const FvMesh& target,
    const fs::path& boundaryDir,
    const CellAddressing& addr,
    MapOrder order,
    double time
)
{
    const VolField<Type> from = VolField<Type>::read(name, source, sourceDir);
    VolField<Type> to = VolField<Type>::read(name, target, boundaryDir);
    if (from.dimensions() != to.dimensions())
    {
        throw FatalIOError("Field " + name + " has other dimensions in the source (" + (sourceDir / name).string() + ")",
                           {(boundaryDir / name).string(), 1, 1}, "dimensions");
    }
    to.internal() = mapCellValues(from, addr, target.C(), order);
    to.correctBoundaryConditions({time, nullptr, nullptr});
    return to;
}

} // namespace

MapCaseFieldsResult mapCaseFields(const MapCaseFieldsOptions& opt, std::ostream& log)
{
    std::error_code ec;
    for (const auto& dir : {opt.sourceCase, opt.targetCase})
    {
        if (!fs::is_directory(dir / "constant/polyMesh", ec))
        {
            throw FatalError("No mesh: " + (dir / "constant/polyMesh").string() + " is not a folder");
        }
    }
    const Instant sourceTime = findSourceTime(opt.sourceCase, opt.sourceTime);
    const fs::path sourceDir = opt.sourceCase / sourceTime.name;
    const std::string outputName = opt.outputTime.empty() ? sourceTime.name : opt.outputTime;
    if (!isTimeName(outputName))
    {
        throw FatalIOError("The output time " + outputName + " is not a time folder's name (a number)", commandLine, "-targetTime");
    }
    const fs::path boundaryDir = opt.targetCase / opt.boundaryTime;
    if (!fs::is_directory(boundaryDir, ec))
    {
        throw FatalIOError("The target's boundary conditions folder " + boundaryDir.string() + " does not exist",
                           commandLine, "-boundaryTime");
    }
    MapCaseFieldsResult result;
    result.outputDir = opt.targetCase / outputName;

    log << "Source: " << opt.sourceCase.string() << " at time " << sourceTime.name << '\n';
    const FvMesh source(readMeshAt(opt.sourceCase, sourceDir, log));
    log << "Target: " << opt.targetCase.string() << ", output time " << outputName << ", boundary conditions from "
        << boundaryDir.string() << '\n';
    PolyMesh targetMesh = readMeshAt(opt.targetCase, result.outputDir, log);
    if (!fs::exists(result.outputDir / "polyMesh/points", ec))
    {
        // A moving target without the output time's points: its own motion's at that time
        if (const auto motion = readMeshMotion(opt.targetCase, targetMesh, opt.motionFactories))
        {
            motion->placePoints(std::stod(outputName), targetMesh.points);
            result.pointsPlaced = true;
            log << "    points placed at t = " << outputName << " s by " << motion->description() << '\n';
        }
    }
    FvMesh target(std::move(targetMesh));
    target.setSchemes(FvSchemes(readDictionary(opt.targetCase / "system/fvSchemes")));
    if (sortedPatchNames(source.polyMesh()) != sortedPatchNames(target.polyMesh()))
    {
        throw FatalError("The patches do not match: the source has " + joined(sortedPatchNames(source.polyMesh()))
                         + " and the target " + joined(sortedPatchNames(target.polyMesh()))
                         + "; map between meshes of the same domain");
    }
    log << "    source " << source.nCells() << " cells, target " << target.nCells() << " cells\n";

    // The fields: given, or every vol field of the source time that the target has too.
    std::vector<std::pair<std::string, std::string>> fields;     // name, class
    auto isVolField = [](const std::string& c) { return c == "volScalarField" || c == "volVectorField"; };
    if (!opt.fields.empty())
    {
        for (const auto& name : opt.fields)
        {
            const std::string cls = foamFileClass(sourceDir / name);
            if (!isVolField(cls))
            {
                throw FatalIOError("Field " + name + " is not a volScalarField or volVectorField of the source at time "
                                   + sourceTime.name + " (" + (sourceDir / name).string() + ")", commandLine, "-fields");
            }
            if (!fs::exists(boundaryDir / name, ec))
            {
                throw FatalIOError("Field " + name + " has no boundary conditions in the target: " + (boundaryDir / name).string()
                                   + " is missing", commandLine, "-fields");
            }
            fields.emplace_back(name, cls);
        }
    }
    else
    {
        std::vector<fs::path> files;
        for (const auto& e : fs::directory_iterator(sourceDir)) if (e.is_regular_file()) files.push_back(e.path());
        std::sort(files.begin(), files.end());
        for (const auto& f : files)
        {
            const std::string name = f.filename().string();
            if (name.ends_with("_0") || !isVolField(foamFileClass(f))) continue;
            if (!fs::exists(boundaryDir / name, ec))
            {
                log << "    " << name << ": not in " << boundaryDir.string() << ", not mapped\n";
                continue;
            }
            fields.emplace_back(name, foamFileClass(f));
        }
        if (fields.empty())
        {
            throw FatalError("No field to map: no volScalarField or volVectorField of " + sourceDir.string()
                             + " has a file in " + boundaryDir.string());
        }
    }

    // Where the target's cell centres are in the source
    const MeshGeometry sourceGeometry{source.Cf(), source.Sf(), source.C(), source.V()};
    const CellLocator sourceLocator(source.polyMesh(), sourceGeometry);
    result.addressing = locateCells(sourceLocator, source.C(), target.C());
    log << "    " << target.nCells() - result.addressing.nOutside << " target cell centres inside source cells, "
        << result.addressing.nOutside << " outside (nearest source cell";
    if (result.addressing.nOutside > 0) log << ", at most " << result.addressing.maxOutsideDistance << " m from its centre";
    log << ")\n";

    std::vector<VolScalarField> scalars;
    std::vector<VolVectorField> vectors;
    for (const auto& [name, cls] : fields)
    {
        log << "    interpolating " << name << (opt.order == MapOrder::second ? " (second order)" : " (first order)") << '\n';
        if (cls == "volScalarField")
            scalars.push_back(mapField<double>(name, source, sourceDir, target, boundaryDir, result.addressing, opt.order, sourceTime.value));
        else
            vectors.push_back(mapField<Vector>(name, source, sourceDir, target, boundaryDir, result.addressing, opt.order, sourceTime.value));
        result.mapped.push_back(name);
    }

    // The flux of the mapped velocity, divergence-free
    std::optional<SurfaceScalarField> phi;
    const auto U = std::find_if(vectors.begin(), vectors.end(), [](const auto& v) { return v.name() == "U"; });
    if (U != vectors.end())
    {
        const auto mappedP = std::find_if(scalars.begin(), scalars.end(), [](const auto& s) { return s.name() == "p"; });
        if (mappedP == scalars.end() && !fs::exists(boundaryDir / "p", ec))
        {
            throw FatalError("The flux of the mapped U needs p's boundary conditions, but " + (boundaryDir / "p").string()
                             + " is missing");
        }
        const VolScalarField p = mappedP != scalars.end() ? *mappedP : VolScalarField::read("p", target, boundaryDir);
        const fs::path fvSolutionFile = opt.targetCase / "system/fvSolution";
        const Dictionary fvSolution = readDictionary(fvSolutionFile);
        const Dictionary& solvers = fvSolution.subDict("solvers");
        Dictionary controls = solvers.found("pcorr") ? solvers.subDict("pcorr") : solvers.subDict("p");
        controls.set("tolerance", opt.fluxTolerance);
        controls.set("relTol", 0.0);
        controls.set("maxIter", std::max(1000, controls.getOrDefault<int>("maxIter", 1000)));
        int nNonOrth = 0;
        for (const char* algorithm : {"PISO", "PIMPLE"})
        {
            if (const Dictionary* d = fvSolution.findDict(algorithm)) nNonOrth = d->getOrDefault<int>("nNonOrthogonalCorrectors", 0);
        }
        log << "    projecting phi = interpolate(U) & Sf onto div(phi) = 0 (pcorr, tolerance " << opt.fluxTolerance << ")\n";
        result.flux = projectFlux(*U, p, controls, nNonOrth, log);
        result.fluxProjected = true;
        log << "    continuity error sum |div(phi)| V / V: " << result.flux.continuityErrorBefore << " 1/s before, "
            << result.flux.continuityErrorAfter << " 1/s after\n";
        phi.emplace("phi", target, DimensionSet{{0, 3, -1, 0, 0, 0, 0}});
        phi->values = result.flux.phi;
        result.mapped.push_back("phi");
        // No face velocity Uf: a moving-mesh solver builds it from the mapped U with its own
        // wall motion at its first step. Mapped (interpolate(U) with this flux's normal
        // component), its walls had the velocity of the boundary conditions evaluated without
        // the mesh's motion, and the first step after each switch of the scaption tutorial
        // felt a force of up to 17 times the step before's (measured, 2026-12-21).
    }

    // Never replace the target's inputs unless asked
    if (!opt.overwrite)
    {
        if (fs::equivalent(result.outputDir, boundaryDir, ec))
        {
            throw FatalIOError("The output folder " + result.outputDir.string() + " holds the target's boundary conditions "
                               "(its inputs): choose another -targetTime or pass -overwrite", commandLine, "-targetTime");
        }
        for (const auto& name : result.mapped)
        {
            if (fs::exists(result.outputDir / name, ec))
            {
                throw FatalIOError("Mapping would replace " + (result.outputDir / name).string() + ": pass -overwrite to replace it",
                                   commandLine, "-overwrite");
            }
        }
    }

    // Written whole or not at all; what the output folder held besides (polyMesh/points,
    // uniform/) is kept.
    AtomicDirectory dir(result.outputDir);
    std::set<std::string> written(result.mapped.begin(), result.mapped.end());
    bool haveUniform = false;
    if (fs::is_directory(result.outputDir, ec))
    {
        for (const auto& e : fs::directory_iterator(result.outputDir))
        {
            const std::string name = e.path().filename().string();
            if (written.count(name)) continue;
            haveUniform = haveUniform || name == "uniform";
            fs::copy(e.path(), dir.path() / name, fs::copy_options::recursive);
        }
    }
    if (!haveUniform && outputName == sourceTime.name && fs::is_directory(sourceDir / "uniform", ec))
    {
        fs::copy(sourceDir / "uniform", dir.path() / "uniform", fs::copy_options::recursive);
    }
    const WriteOptions wopts = Time(opt.targetCase).writeOptions();
    for (const auto& s : scalars) s.write(dir.path(), wopts);
    for (const auto& v : vectors) v.write(dir.path(), wopts);
    if (phi) phi->write(dir.path(), wopts);
    if (result.pointsPlaced) writeMovedPoints(dir.path(), target.polyMesh().points, wopts);
    dir.commit();
    log << "Written " << result.outputDir.string() << ": " << joined(result.mapped)
        << (result.pointsPlaced ? " and polyMesh/points" : "") << '\n';
    return result;
}

} // namespace aqua
