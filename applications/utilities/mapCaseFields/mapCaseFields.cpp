// mapCaseFields: maps the volume fields of a source case at one time onto this case's mesh
// (the same domain meshed again, e.g. after a moving body's mesh has turned too far), with
// second-order interpolation (cell value + least-squares gradient) or first order, the target's
// own boundary conditions, and phi rebuilt from the mapped U and made divergence-free.
// Writes <case>/<time>/ atomically (doc/mapCaseFields.md). Named so as not to hide
// OpenFOAM's mapFields on the PATH.
//
// Sample runs:
//     mapCaseFields ../band1 -case band2 -sourceTime 0.25
//     mapCaseFields ../band1 -case band2 -fields '(U p)' -firstOrder -targetTime 0.25
#include "argList.hpp"
#include "mapCaseFields.hpp"
#include "skinnedMeshMotion.hpp"

#include <iostream>
#include <sstream>

namespace
{

//- "(U p)" or "U p" -> {U, p}
std::vector<std::string> fieldNames(std::string text)
{
    for (char& c : text) if (c == '(' || c == ')' || c == ',') c = ' ';
    std::istringstream is(text);
    std::vector<std::string> names;
    for (std::string n; is >> n;) names.push_back(n);
    return names;
}

} // namespace

int main(int argc, char* argv[])
{
    return aqua::runApplication([&]
    {
        aqua::ArgList args
        (
            "mapCaseFields",
            "Maps the volScalarFields and volVectorFields of <sourceCase> at one time onto the mesh of this case "
            "(target cell centres located in the source cells; value + gradient . offset), keeps the target's "
            "boundary conditions (from -boundaryTime), rebuilds phi from U and projects it to zero divergence, "
            "and writes <case>/<time>/ atomically. A moving target (constant/dynamicMeshDict: solidBody or skinnedMotion) "
            "without <time>/polyMesh/points is mapped onto its motion's points at that time, written with the fields."
        );
        args.addArgument("sourceCase", "The case to map from");
        args.addOption("sourceTime", "time", "The source time (default: its latest)");
        args.addOption("targetTime", "time", "The output time folder of this case (default: the source time's name)");
        args.addOption("boundaryTime", "time", "This case's folder with the boundary conditions (default 0)");
        args.addOption("fields", "(names)", "Only these fields (default: every vol field of the source time that the target has)");
        args.addBoolOption("firstOrder", "The source cell's value, without the gradient term");
        args.addOption("fluxTolerance", "value", "Tolerance of the flux projection's pcorr solver (default 1e-12)");
        args.addBoolOption("overwrite", "Allow replacing field files of the output folder (also the target's inputs)");
        if (!args.parse(argc, argv)) return 0;
        args.printBanner(std::cout);

        aqua::MapCaseFieldsOptions opt;
        opt.sourceCase = args.argument(0);
        opt.targetCase = args.caseDir();
        opt.sourceTime = args.getOrDefault<std::string>("sourceTime", "");
        opt.outputTime = args.getOrDefault<std::string>("targetTime", "");
        opt.boundaryTime = args.getOrDefault<std::string>("boundaryTime", "0");
        if (args.found("fields")) opt.fields = fieldNames(args.get<std::string>("fields"));
        opt.order = args.found("firstOrder") ? aqua::MapOrder::first : aqua::MapOrder::second;
        opt.overwrite = args.found("overwrite");
        opt.fluxTolerance = args.getOrDefault<double>("fluxTolerance", 1e-12);
        opt.motionFactories = aqua::skinnedMotionFactories();
        if (!(opt.fluxTolerance > 0))
        {
            throw aqua::FatalIOError("-fluxTolerance must be positive", {"command line", 0, 0}, "-fluxTolerance");
        }
        aqua::mapCaseFields(opt, std::cout);
        std::cout << "\nEnd\n";
        return 0;
    });
}
