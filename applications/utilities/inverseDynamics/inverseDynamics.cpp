// inverseDynamics: net joint forces and moments at the wrist, elbow and shoulder (METHOD.md
// section 6; libraries/jointLoads/armInverseDynamics.hpp) from constant/kinematics, the Dumas
// 2007 segment parameters, constant/segmentVolumes and postProcessing/hydroLoads, for the
// scenarios of system/inverseDynamicsDict (default waterSupine, waterSitting, land). Writes
// postProcessing/inverseDynamics/<scenario>/<joint>.dat and .sto (doc/inverseDynamics.md).
//
// Sample runs:
//     inverseDynamics -case tutorials/swimming/scaption
#include "argList.hpp"
#include "armInverseDynamics.hpp"

#include <iostream>

int main(int argc, char* argv[])
{
    return aqua::runApplication([&]
    {
        aqua::ArgList args
        (
            "inverseDynamics",
            "Writes postProcessing/inverseDynamics/<scenario>/{wrist,elbow,shoulder}.dat and .sto: joint force and "
            "moment in the ICS, the proximal segment frame and the JCS (non-orthogonal and orthogonal), in N, N m, "
            "%BW and %BW*AL. Reads system/inverseDynamicsDict (bodyMass; segmentParameters; fluidDensity; "
            "fluidLoads hydroLoads|none; hydroLoadsDir; segmentVolumes; armLength; scenarios { name { gravity; "
            "fluid; } }), constant/kinematics, constant/skeleton, constant/segmentVolumes, postProcessing/hydroLoads."
        );
        if (!args.parse(argc, argv)) return 0;
        args.printBanner(std::cout);
        const aqua::ArmAnalysis analysis = aqua::analyseArm(args.caseDir(), std::cout);
        aqua::writeInverseDynamics(analysis, args.caseDir() / "postProcessing/inverseDynamics", std::cout);
        std::cout << "\nEnd\n";
        return 0;
    });
}
