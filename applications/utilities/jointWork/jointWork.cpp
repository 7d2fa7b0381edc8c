// jointWork: joint power and work, the 3D moment-velocity angle, segment energies, internal
// work, MMEE, the power balance and W_rel water/land, per cycle and as mean +- SD (METHOD.md
// section 7; libraries/jointLoads/jointWork.hpp), from the same analysis as inverseDynamics
// (system/inverseDynamicsDict) and the cycles of system/jointWorkDict. Writes
// postProcessing/jointWork/ (doc/jointWork.md) and prints the summary.
//
// Sample runs:
//     jointWork -case tutorials/swimming/scaption
#include "argList.hpp"
#include "jointWork.hpp"

#include <iostream>

int main(int argc, char* argv[])
{
    return aqua::runApplication([&]
    {
        aqua::ArgList args
        (
            "jointWork",
            "Writes postProcessing/jointWork/<scenario>/{timeSeries,cycles,normalised}.dat, summary.dat and PNG "
            "plots (gnuplot, if installed): joint power, W+ W- (J/kg), mean powers (W/kg), shares, 3D angle bands, "
            "energies, internal work, MMEE, W_extra, power-balance residual, W_rel, ballast impulse check. Reads "
            "system/inverseDynamicsDict (as inverseDynamics) and system/jointWorkDict (cycles { method "
            "period|analytic|times|marker; ... }; ballast { mass; netBuoyancy; }; normalisedPoints; plots)."
        );
        if (!args.parse(argc, argv)) return 0;
        args.printBanner(std::cout);
        const aqua::ArmAnalysis analysis = aqua::analyseArm(args.caseDir(), std::cout);
        const auto settings = aqua::readJointWorkSettings(args.caseDir(), analysis.time);
        const auto result = aqua::computeJointWork(analysis, settings);
        aqua::writeJointWork(analysis, result, args.caseDir() / "postProcessing/jointWork", std::cout);
        std::cout << "\nEnd\n";
        return 0;
    });
}
