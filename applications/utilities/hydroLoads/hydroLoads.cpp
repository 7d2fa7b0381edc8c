// hydroLoads: the water's loads on the body patches at written times (libraries/loads/
// hydroLoads.hpp): pressure, viscous and total force, moments, centre of pressure and the
// water's power per patch and for the whole body, in the ICS and in the segment frames
// (constant/kinematics). The same code as pisoFoamLike's hydroLoads function object, so both
// agree exactly at written times. Settings: system/hydroLoadsDict, else controlDict's hydroLoads
// function object, else the defaults (doc/hydroLoads.md).
//
// Sample runs:
//     hydroLoads -case myCase                  (all written times)
//     hydroLoads -case myCase -latestTime
//     hydroLoads -case myCase -time 0.1:0.5
#include "argList.hpp"
#include "hydroLoads.hpp"
#include "timeSelector.hpp"

#include <iostream>

int main(int argc, char* argv[])
{
    return aqua::runApplication([&]
    {
        aqua::ArgList args
        (
            "hydroLoads",
            "Writes postProcessing/hydroLoads/<firstTime>/<patch>.dat and body.dat: pressure, viscous and total "
            "force (N), moment about the ICS origin, CofR and the segment origin (N m), centre of pressure (m), "
            "water power (W), in the ICS and the segment frames, for the selected written times. Settings: "
            "system/hydroLoadsDict (patches; body; rho rhoInf; rhoInf; pRef; CofR; kinematics), else the "
            "hydroLoads function object of system/controlDict."
        );
        args.addTimeOptions();
        if (!args.parse(argc, argv)) return 0;
        args.printBanner(std::cout);
        aqua::writeHydroLoads(args.caseDir(), aqua::selectTimes(args), args.caseDir() / "postProcessing/hydroLoads", std::cout);
        std::cout << "\nEnd\n";
        return 0;
    });
}
