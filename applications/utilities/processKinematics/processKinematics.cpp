// processKinematics: the motion of the right upper limb and thorax, from marker trajectories
// (C3D, Qualisys TSV, OpenSim TRC), an analytic scaption or sculling, or a table of joint
// angles (jointAnglesMotion.hpp), as segment poses M0s(t), joint
// angles, angular and linear velocities and accelerations in constant/kinematics/ (tables
// described in libraries/kinematics/writeKinematicsTables.hpp).
//
// Reads system/kinematicsDict (keywords: libraries/kinematics/kinematicsSettings.hpp and
// README.md beside this file) and constant/skeleton if present (skeleton.hpp).
//
// Sample runs:
//     processKinematics -case tutorials/swimming/scaption
//     processKinematics -case myTrial              (source c3d; file "markers/trial.c3d";)
//     processKinematics -case myAngles             (source jointAngles; file "jointAngles.dat";)
#include "argList.hpp"
#include "dictionaryIO.hpp"
#include "jointAnglesMotion.hpp"
#include "kinematicsSettings.hpp"
#include "markerKinematics.hpp"
#include "readMarkerFile.hpp"
#include "syntheticC3d.hpp"
#include "writeKinematicsTables.hpp"

#include <iostream>

int main(int argc, char* argv[])
{
    return aqua::runApplication([&]
    {
        aqua::ArgList args
        (
            "processKinematics",
            "Writes constant/kinematics/ (segment poses, joint angles, velocities, accelerations) from the markers "
            "or the analytic motion or joint-angle table of system/kinematicsDict: source c3d|tsv|trc|scaption|sculling|jointAngles; file; labelMap { IJ "
            "\"label\"; ... }; maxGap (frames); filter { type butterworth|none; cutoff (Hz); }; glenohumeralCentre "
            "{ method sphereFit|marker|regression; markers (EL EM); sex male|female; }; scaption { minElevation maxElevation "
            "planeAngle (deg) period duration reversalTime (s) rate (Hz) }; sculling { period duration (s) rate (Hz) elevation|planeAngle|axialRotation|"
            "elbowFlexion { mean (deg) harmonics (order amplitude phase ...) } }."
        );
        args.addOption("dict", "file", "Read this dictionary (relative to the case) instead of system/kinematicsDict");
        args.addOption("writeSyntheticC3d", "file", "Write the markers of the analytic motion (source scaption or "
                       "sculling; at the landmarks of constant/landmarks, else built on constant/skeleton) as a C3D file at the motion's "
                       "rate instead of the tables");
        args.addOption("noise", "m", "With -writeSyntheticC3d: standard deviation of the marker noise (default 0)");
        args.addOption("gaps", "L:first:n,...", "With -writeSyntheticC3d: gaps, e.g. EL:10:5,M3:100:20 (0-based frames)");
        if (!args.parse(argc, argv)) return 0;
        args.printBanner(std::cout);

        const auto settings = aqua::readKinematicsSettings
        (
            aqua::readDictionary(args.caseDir() / args.getOrDefault<std::string>("dict", "system/kinematicsDict"), args.caseDir()),
            args.caseDir()
        );
        settings.print(std::cout);
        const auto outDir = args.caseDir() / "constant/kinematics";

        if (args.found("writeSyntheticC3d"))
        {
            const aqua::SyntheticC3dRequest request
            {
                args.caseDir() / args.get<std::string>("writeSyntheticC3d"),
                args.getOrDefault<double>("noise", 0.0),
                args.getOrDefault<std::string>("gaps", ""),
                args.caseDir() / "constant/landmarks"
            };
            aqua::writeSyntheticC3d(settings, request, std::cout);
            std::cout << "\nEnd\n";
            return 0;
        }

        if (settings.source == "scaption")
        {
            const aqua::ScaptionMotion motion(settings.skeleton, settings.scaption);
            const auto kinematics = motion.sample(settings.scaptionRate, settings.scaptionDuration);
            aqua::writeKinematicsTables(outDir, kinematics, "analytic scaption (system/kinematicsDict)");
            std::cout << "Wrote " << kinematics.nFrames() << " frames of the analytic scaption to " << outDir.string() << '\n';
        }
        else if (settings.source == "sculling")
        {
            const aqua::ScullingMotion motion(settings.skeleton, settings.sculling);
            const auto kinematics = motion.sample(settings.scullingRate, settings.scullingDuration);
            aqua::writeKinematicsTables(outDir, kinematics, "analytic sculling (system/kinematicsDict)");
            std::cout << "Wrote " << kinematics.nFrames() << " frames of the analytic sculling to " << outDir.string() << '\n';
        }
        else if (settings.source == "jointAngles")
        {
            const auto kinematics = aqua::jointAnglesKinematics(settings.skeleton, aqua::readJointAngleTable(settings.file));
            aqua::writeKinematicsTables(outDir, kinematics, "joint angles of " + settings.file.string());
            std::cout << "Wrote " << kinematics.nFrames() << " frames of the joint-angle table to " << outDir.string() << '\n';
        }
        else
        {
            std::vector<std::string> warnings;
            const auto markers = aqua::readMarkerFile(settings.file, settings.format, warnings, settings.allowTruncated);
            for (const auto& w : warnings) std::cout << "Warning: " << w << '\n';
            std::cout << "Read " << markers.nFrames() << " frames of " << markers.nMarkers() << " markers at "
                      << markers.rate << " Hz from " << settings.file.string() << '\n';
            const auto result = aqua::markerKinematics(markers, settings, std::cout);
            aqua::writeKinematicsTables(outDir, result.kinematics, "markers of " + settings.file.string(), &result.landmarks);
            std::cout << "Wrote " << result.kinematics.nFrames() << " frames to " << outDir.string() << '\n';
        }
        std::cout << "\nEnd\n";
        return 0;
    });
}
