// makeMannequin: AquaID's test subject. From height, mass and sex writes a smooth, closed,
// outward-oriented upper body with the right arm in a chosen rest pose (libraries/surface/
// mannequin.hpp: the anthropometric sources, the implicit surface), meshed with CGAL's
// Surface_mesher, and its landmarks and skeleton (doc/caseFiles.md, doc/makeMannequin.md).
//
// Sample runs:
//     makeMannequin -case tutorials/swimming/scaption
//     makeMannequin -case test -height 1.65 -mass 60 -sex female -coarse
#include "argList.hpp"
#include "mannequin.hpp"
#include "massProperties.hpp"
#include "meshImplicitSurface.hpp"

#include <cmath>
#include <iostream>
#include <sstream>

int main(int argc, char* argv[])
{
    return aqua::runApplication([&]
    {
        aqua::ArgList args
        (
            "makeMannequin",
            "Writes constant/triSurface/body.stl (m), constant/landmarks and constant/skeleton for a "
            "synthetic upper body (trunk, neck stub, right arm) of the given height, mass and sex."
        );
        args.addOption("height", "m", "Standing height (default 1.80)");
        args.addOption("mass", "kg", "Body mass (default 75)");
        args.addOption("sex", "male|female", "Sex (default male)");
        args.addOption("elevation", "deg", "Rest-pose humerus elevation from the downward vertical (default 90)");
        args.addOption("planeAngle", "deg", "Rest-pose plane of elevation from the sagittal plane towards lateral (default 30)");
        args.addOption("axialRotation", "deg", "Rest-pose rotation of the arm about the humerus, right-handed about its distal "
                       "direction (external rotation of the right arm +), -180-180 (default 0)");
        args.addOption("elbowFlexion", "deg", "Rest-pose elbow flexion, the forearm turned towards the palm, 0-120 (default 0)");
        args.addOption("triangles", "N", "About this many surface triangles (default 40000)");
        args.addBoolOption("coarse", "About 6000 triangles, for tests");
        if (!args.parse(argc, argv)) return 0;
        args.printBanner(std::cout);

        // An option's value inside the range the Mannequin accepts (mannequin.cpp): open (lo, hi), or [lo, hi] when
        // `closed`; else a command-line error.
        auto option = [&](const char* name, double deflt, double lo, double hi, const char* unit, bool closed = false)
        {
            const double v = args.getOrDefault<double>(name, deflt);
            if (!(closed ? v >= lo && v <= hi : v > lo && v < hi))
            {
                std::ostringstream os;
                os << '-' << name << ' ' << v << " is out of range " << (closed ? '[' : '(') << lo << ", " << hi
                   << (closed ? ']' : ')') << ' ' << unit;
                throw aqua::FatalIOError(os.str(), {"command line", 0, 0}, std::string("-") + name);
            }
            return v;
        };
        constexpr double deg = M_PI / 180;
        aqua::MannequinParameters p;
        p.height = option("height", p.height, 0.5, 2.5, "m");
        p.mass = option("mass", p.mass, 10, 250, "kg");
        const std::string sex = args.getOrDefault<std::string>("sex", "male");
        if (sex != "male" && sex != "female")
        {
            throw aqua::FatalIOError("Unknown sex \"" + sex + "\"", {"command line", 0, 0}, "-sex", {"male", "female"});
        }
        p.female = sex == "female";
        p.elevation = option("elevation", 90, 0, 180, "deg", true) * deg;
        p.planeAngle = args.getOrDefault<double>("planeAngle", 30) * deg;
        p.axialRotation = option("axialRotation", 0, -180, 180, "deg", true) * deg;
        p.elbowFlexion = option("elbowFlexion", 0, 0, 120, "deg", true) * deg;
        const int nTriangles = args.found("coarse") ? 6000 : args.getOrDefault<int>("triangles", 40000);
        if (nTriangles < 1000 || nTriangles > 5000000)
        {
            throw aqua::FatalIOError("-triangles must be between 1000 and 5000000", {"command line", 0, 0}, "-triangles");
        }
        std::cout << "Mannequin: height " << p.height << " m, mass " << p.mass << " kg, " << sex << ", arm at "
                  << p.elevation / deg << " deg elevation in the plane " << p.planeAngle / deg
                  << " deg from sagittal, turned " << p.axialRotation / deg << " deg about the humerus, elbow flexed "
                  << p.elbowFlexion / deg << " deg; about " << nTriangles << " triangles\n";

        const aqua::Mannequin mannequin(p);
        const aqua::ImplicitSurface implicit
            {[&](const aqua::Vector& x) { return mannequin.value(x); }, mannequin.inside(), mannequin.boundingRadius()};
        const aqua::TriSurface body = aqua::meshImplicitSurface(implicit, nTriangles);
        aqua::writeMannequinFiles(args.caseDir(), mannequin, body);

        const aqua::VolumeIntegrals v = aqua::volumeIntegrals(body);
        std::cout << "Wrote " << body.triangles.size() << " triangles, " << body.points.size() << " points (area "
                  << aqua::surfaceArea(body) << " m^2, volume " << v.volume << " m^3) to constant/triSurface/body.stl,\n"
                  << "and constant/landmarks, constant/skeleton\n\nEnd\n";
        return 0;
    });
}
