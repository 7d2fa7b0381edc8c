// The swimming tutorial end to end on its tiny case (tutorials/swimming/scaption, Allrun -tiny:
// about 9,200-9,600 cells on each of four meshes, rest poses 40, 60, 90 and 150 degrees
// (system/bands), 334 solver steps over two cycles of 30-180 degrees in 13 segments, the flow
// mapped from mesh to mesh at each of the 12 switches; kinematics at 1000 Hz): every step runs and writes what
// the next one reads; the solver's loads tables, joined over the segments, hold one row per
// step at the step's time; on land the shoulder's positive work over the analysed cycle is the
// arm's potential-energy rise m g dh between the lowest and the highest elevation (constant
// angular speed: the kinetic energy is the same at both; the sampled reversal costs about
// 2 h / T = 0.06 % with h = 1 ms, T = 3.33 s); the power balance closes on land. The pressure picture is
// made when pvbatch is there and skipped with a message when not; Allrun.sweep -collect, given
// this run as its one speed, tabulates jointWork's values and the peak |M| of shoulder.dat.
#include "armInverseDynamics.hpp"
#include "dictionaryIO.hpp"
#include "jointLoads/armCase.hpp"
#include "parallel/parallelRunHelpers.hpp"
#include "polyMesh.hpp"
#include "tinyTutorial.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace aqua;
using namespace aqua::test;
namespace fs = std::filesystem;

TEST(scaptionTutorial, tinyCaseEndToEnd)
{
    TempDir dir;
    const TinyTutorialRun tiny = runTinyTutorial(dir.path(), "swimming/scaption");
    const fs::path& c = tiny.caseDir;
    const CommandResult& r = tiny.result;
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("Allrun: done"), std::string::npos) << r.output;

    // every step's log ends with End: the mesh of the first segment (rest 40) in the case, the
    // others in bands/elevation<rest>; the solver's log per segment (log.pisoFoamLike.<start>),
    // the mapping's per switch in its target (log.mapCaseFields.<time>)
    const fs::path e60 = c / "bands/elevation60", e90 = c / "bands/elevation90", e150 = c / "bands/elevation150";
    auto finished = [](const fs::path& log)
    {
        ASSERT_TRUE(fs::exists(log)) << log;
        EXPECT_NE(readText(log).find("\nEnd\n"), std::string::npos) << log;
    };
    for (const char* app : {"makeMannequin", "scanToMesh", "computeSkinWeights", "processKinematics", "animateBoundary"})
    {
        for (const fs::path& where : {c, e60, e90, e150}) finished(where / ("log." + std::string(app)));
    }
    finished(c / "log.inverseDynamics");
    finished(c / "log.jointWork");
    // the segments (start, case): up from 30 deg on the rest-40 mesh, at 55 deg on to the
    // rest-60 one, at 84 to the rest-90, at 111 to the rest-150 up to 180 and back, and so on
    // (each switch in the middle of two bands' overlap, rounded to the step)
    const std::vector<std::pair<std::string, fs::path>> segments
        {{"0", c}, {"0.28", e60}, {"0.6", e90}, {"0.9", e150}, {"2.44", e90}, {"2.72", e60}, {"3.04", c},
         {"3.62", e60}, {"3.94", e90}, {"4.24", e150}, {"5.76", e90}, {"6.06", e60}, {"6.38", c}};
    for (std::size_t i = 0; i < segments.size(); ++i)
    {
        const auto& [start, where] = segments[i];
        const fs::path log = where / ("log.pisoFoamLike." + start);
        finished(log);
        EXPECT_NE(readText(log).find("Selecting dynamicFvMesh: skinnedMotion"), std::string::npos) << log;
        if (i == 0) continue;
        finished(where / ("log.mapCaseFields." + start));
        EXPECT_NE(readText(where / ("log.mapCaseFields." + start)).find("points placed at t = " + start), std::string::npos);
        for (const char* f : {"U", "p", "phi", "polyMesh/points"})
        {
            EXPECT_TRUE(fs::exists(where / start / f)) << where / start / f;                 // mapped
            EXPECT_TRUE(fs::exists(segments[i - 1].second / start / f)) << start << ' ' << f;   // written
        }
        // the face velocity is the solver's, built from the mapped U with its wall motion
        EXPECT_FALSE(fs::exists(where / start / "Uf")) << where / start;
        EXPECT_NE(readText(where / ("log.pisoFoamLike." + start)).find("Constructing face velocity Uf"), std::string::npos);
    }

    // what each step hands the next
    for (const char* f : {"constant/triSurface/body.stl", "constant/landmarks", "constant/skeleton",
                          "constant/polyMesh/points", "constant/polyMesh/boundary", "constant/segmentVolumes",
                          "postProcessing/scanToMesh/report.dat", "constant/skinWeights",
                          "constant/kinematics/poses.dat", "constant/kinematics/jointAngles.dat",
                          "constant/motion/motionProperties", "constant/motion/transforms.dat",
                          "postProcessing/animateBoundary/quality.dat",
                          "postProcessing/animateBoundary/preview/body.vtk.series",
                          "0.1/U", "0.1/p", "0.1/phi", "0.1/polyMesh/points", "6.68/U", "6.68/polyMesh/points",
                          "bands/elevation150/constant/polyMesh/points", "bands/elevation150/constant/skinWeights",
                          "bands/elevation150/constant/motion/transforms.dat",
                          "bands/elevation150/postProcessing/animateBoundary/quality.dat",
                          "postProcessing/jointWork/summary.dat"})
    {
        EXPECT_TRUE(fs::exists(c / f)) << f;
    }
    for (const char* s : {"waterSupine", "waterSitting", "land"})
    {
        for (const char* j : {"wrist", "elbow", "shoulder"})
        {
            EXPECT_TRUE(fs::exists(c / "postProcessing/inverseDynamics" / s / (std::string(j) + ".dat"))) << s << j;
            EXPECT_TRUE(fs::exists(c / "postProcessing/inverseDynamics" / s / (std::string(j) + ".sto"))) << s << j;
        }
        for (const char* f : {"timeSeries.dat", "cycles.dat", "normalised.dat"})
        {
            EXPECT_TRUE(fs::exists(c / "postProcessing/jointWork" / s / f)) << s << f;
        }
    }

    // the solver's loads, the segments' tables joined in time order (as inverseDynamics joins
    // them): one row per step, at t = k deltaT, for every body patch
    const Dictionary control = readDictionary(c / "system/controlDict", c);
    const double deltaT = control.get<double>("deltaT");
    const double endTime = control.get<double>("endTime");      // the last segment's
    const long nSteps = std::lround(endTime / deltaT);
    ASSERT_EQ(nSteps, 334);                                     // 2 x 3.333 s, rounded up to a step
    for (const char* patch : {"thorax", "upperArm", "forearm", "hand", "body"})
    {
        std::vector<std::vector<double>> rows;
        std::size_t it = 0, fx = 0;
        for (const auto& segment : segments)
        {
            const NamedTable t = readNamedTable(c / "postProcessing/hydroLoads" / segment.first / (std::string(patch) + ".dat"));
            it = t.col("time [s]");
            fx = t.col("force.x [N]");
            rows.insert(rows.end(), t.rows.begin(), t.rows.end());
        }
        ASSERT_EQ(long(rows.size()), nSteps) << patch;
        for (long k = 0; k < nSteps; ++k)
        {
            EXPECT_NEAR(rows[std::size_t(k)][it], double(k + 1) * deltaT, 1e-9) << patch << " row " << k;
            EXPECT_TRUE(std::isfinite(rows[std::size_t(k)][fx])) << patch << " row " << k;
        }
    }

    // land: the shoulder's W+ over the analysed cycle [T, 2T] against m g dh of the arm between
    // the lowest (t = T) and the highest (t = 3T/2) elevation
    const Dictionary kin = readDictionary(c / "system/kinematicsDict", c);
    const double T = kin.subDict("scaption").get<double>("period");
    const double rate = kin.subDict("scaption").get<double>("rate");
    std::ostringstream log;
    const ArmSettings settings = readArmSettings(c);
    const ChainModel model = armChainModel(settings, c, log);
    const SegmentKinematics K = readKinematicsTables(c / "constant/kinematics");
    const Segment segs[3] = {Segment::hand, Segment::forearm, Segment::upperArm};
    const std::size_t lowest = std::size_t(std::lround(T * rate)), highest = std::size_t(std::lround(1.5 * T * rate));
    double mgdh = 0;
    for (int k = 0; k < 3; ++k)
    {
        const ChainSegment& s = model.segment(k);
        const Eigen::Vector4d cS(s.inertia.centreOfMass[0], s.inertia.centreOfMass[1], s.inertia.centreOfMass[2], 1);
        mgdh += s.inertia.mass * 9.81 * ((K[segs[k]].M[highest] * cS)[1] - (K[segs[k]].M[lowest] * cS)[1]);
    }
    ASSERT_GT(mgdh, 1.0);       // J: about 0.25 m of rise of 3.5 kg
    const fs::path summary = c / "postProcessing/jointWork/summary.dat";
    const double Wland = summaryValue(summary, "land", "Wpos", "shoulder") * settings.bodyMass;
    EXPECT_NEAR(Wland, mgdh, 0.01 * mgdh);
    std::cout << "land shoulder W+ " << Wland << " J, m g dh " << mgdh << " J\n";
    EXPECT_LT(summaryValue(summary, "land", "balanceResidual", "arm"), 1e-6);

    // one complete cycle analysed (the first, from rest, is not complete in the loads)
    const NamedTable cycles = readNamedTable(c / "postProcessing/jointWork/land/cycles.dat");
    ASSERT_EQ(cycles.rows.size(), 1u);
    EXPECT_NEAR(cycles.rows[0][cycles.col("start [s]")], T, 1e-7);      // cycles.dat has 8 digits

    // the water does work on the arm's way up and down: more shoulder work than on land
    EXPECT_GT(summaryValue(summary, "waterSitting", "Wpos", "shoulder") * settings.bodyMass, Wland);

    // the pressure picture: rendered when pvbatch (and a display) is there, else skipped with a message
    // (or, when the virtual display fails three times, skipped saying so: an X server's failure,
    // not AquaID's)
    if (run("command -v pvbatch && command -v xvfb-run").exitCode == 0
        && r.output.find("pvbatch could not get an X display 3 times") == std::string::npos)
    {
        EXPECT_TRUE(fs::exists(c / "postProcessing/pressurePeak/pressure-peak.png"));
        EXPECT_NE(r.output.find("Pose check"), std::string::npos) << r.output;
    }
    else
    {
        EXPECT_NE(r.output.find("no pressure picture"), std::string::npos) << r.output;
    }

    // Allrun.sweep -collect with this run as the sweep's one speed: per scenario, jointWork's
    // shoulder values and the largest |M| of shoulder.dat within the analysed cycle
    const fs::path one = c / "sweep/speed90";
    for (const char* f : {"system", "postProcessing/jointWork", "postProcessing/inverseDynamics", "postProcessing/scanToMesh"})
    {
        fs::create_directories(one / f);
        fs::copy(c / f, one / f, fs::copy_options::recursive);
    }
    const CommandResult sweep = run("cd " + c.string() + " && ./Allrun.sweep -collect");
    ASSERT_EQ(sweep.exitCode, 0) << sweep.output;
    std::map<std::string, std::vector<std::string>> rows;   // scenario -> fields
    {
        std::istringstream is(readText(c / "sweep/summary.dat"));
        for (std::string line; std::getline(is, line);)
        {
            if (line.empty() || line[0] == '#') continue;
            std::vector<std::string> fields;
            std::istringstream ls(line);
            for (std::string f; std::getline(ls, f, '\t');) fields.push_back(f);
            ASSERT_EQ(fields.size(), 13u) << line;
            rows[fields[0]] = fields;
        }
    }
    ASSERT_EQ(rows.size(), 3u);
    for (const char* s : {"waterSupine", "waterSitting", "land"})
    {
        const std::vector<std::string>& f = rows[s];
        ASSERT_EQ(f.size(), 13u) << s;
        EXPECT_EQ(f[1], "90") << s;
        const double Wpos = summaryValue(summary, s, "Wpos", "shoulder");
        EXPECT_NEAR(std::stod(f[4]), Wpos, 1e-5 * std::abs(Wpos)) << s;
        EXPECT_NEAR(std::stod(f[10]), summaryValue(summary, s, "propulsion", "shoulder"), 0.01) << s;
        const NamedTable sh = readNamedTable(c / "postProcessing/inverseDynamics" / s / "shoulder.dat");
        const NamedTable cy = readNamedTable(c / "postProcessing/jointWork" / s / "cycles.dat");
        const double t0 = cy.rows[0][cy.col("start [s]")], t1 = cy.rows[0][cy.col("end [s]")];
        double peak = 0, tPeak = 0;
        for (const std::vector<double>& row : sh.rows)
        {
            const double t = row[sh.col("time [s]")];
            const double m = std::hypot(row[sh.col("ics.momentNormalised.x [%BW*AL]")],
                                        row[sh.col("ics.momentNormalised.y [%BW*AL]")],
                                        row[sh.col("ics.momentNormalised.z [%BW*AL]")]);
            if (t > t0 - 1e-9 && t < t1 + 1e-9 && m > peak) { peak = m; tPeak = t; }
        }
        EXPECT_NEAR(std::stod(f[8]), peak, 1e-5 * peak) << s;
        EXPECT_NEAR(std::stod(f[9]), tPeak, 1e-9) << s;
        std::cout << s << ": peak shoulder |M| " << peak << " %BW*AL at " << tPeak << " s\n";
    }
    EXPECT_EQ(rows["land"][7], "100");
    if (run("command -v gnuplot").exitCode == 0)
    {
        for (const char* png : {"moment.png", "power.png", "Wrel.png", "jcsMoment-waterSupine.png",
                                "jcsMoment-waterSitting.png", "jcsMoment-land.png"})
        {
            EXPECT_TRUE(fs::exists(c / "sweep" / png)) << png;
        }
    }

    // The same case on 2 processes (issue 9): its first 5 steps serially and with mpirun -np 2
    // (scotch), both with tight tolerances (BoomerAMG for p and pcorr); U and p at the end and
    // every column of every loads table agree to 1e-6 of the column's largest value.
    {
        const fs::path serial = dir / "twoProcesses/serial", parallel = dir / "twoProcesses/parallel";
        for (const fs::path& d : {serial, parallel})
        {
            for (const char* f : {"0", "constant", "system"})
            {
                fs::create_directories(d / f);
                fs::copy(c / f, d / f, fs::copy_options::recursive);
            }
            fs::remove(d / "system/segmentSettings");    // the last segment's start and end
            writeText(d / "system/runSettings", "endTime 0.1;\ndeltaT 0.02;\n");
            writeText(d / "system/fvSolution", "FoamFile { version 2.0; format ascii; class dictionary; object fvSolution; }\n"
                "solvers {\n"
                "  p { solver PCG; preconditioner BoomerAMG; tolerance 1e-12; relTol 0; }\n"
                "  pFinal { $p; }\n  \"pcorr.*\" { $p; }\n"
                "  U { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-12; relTol 0; }\n"
                "}\nPISO { nCorrectors 2; nNonOrthogonalCorrectors 1; }\n");
            writeText(d / "system/decomposeParDict", "FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n"
                "numberOfSubdomains 2;\nmethod scotch;\n");
        }
        // hypre starts MPI in the serial run as well: without LeakSanitizer, as under mpirun
        const CommandResult rs = run(withoutLeakCheck + " " + bin("pisoFoamLike") + " -case " + serial.string());
        ASSERT_EQ(rs.exitCode, 0) << rs.output;
        const CommandResult rd = run(bin("decomposeCase") + " -case " + parallel.string());
        ASSERT_EQ(rd.exitCode, 0) << rd.output;
        const CommandResult rp = runParallel(2, parallel);
        ASSERT_EQ(rp.exitCode, 0) << rp.output;
        EXPECT_NE(rp.output.find("BoomerAMGPCG:  Solving for p"), std::string::npos) << rp.output;
        const CommandResult rr = run(bin("reconstructCase") + " -latestTime -case " + parallel.string());
        ASSERT_EQ(rr.exitCode, 0) << rr.output;

        const std::size_t n = std::size_t(PolyMesh::read(c / "constant/polyMesh").nCells());
        const double dU = relativeL2(readInternal<Vector>(parallel / "0.1/U", n), readInternal<Vector>(serial / "0.1/U", n));
        const double dp = relativeL2(readInternal<double>(parallel / "0.1/p", n), readInternal<double>(serial / "0.1/p", n));
        std::cout << "two processes: relative L2 of U " << dU << ", of p " << dp << '\n';
        EXPECT_LT(dU, 1e-6);
        EXPECT_LT(dp, 1e-6);
        double worst = 0;
        for (const char* patch : {"thorax", "upperArm", "forearm", "hand", "body"})
        {
            const fs::path table = fs::path("postProcessing/hydroLoads/0") / (std::string(patch) + ".dat");
            const NamedTable a = readNamedTable(serial / table), b = readNamedTable(parallel / table);
            ASSERT_EQ(a.rows.size(), 5u) << patch;
            worst = std::max(worst, expectColumnsAgree(b.rows, a.rows, 1e-6, patch));
        }
        std::cout << "two processes: loads tables within " << worst << " of each column's largest value\n";
    }

    // Allclean restores the committed case
    ASSERT_EQ(run("cd " + c.string() + " && ./Allclean").exitCode, 0);
    for (const char* f : {"0", "0.1", "6.68", "postProcessing", "constant/polyMesh", "constant/kinematics",
                          "log.pisoFoamLike.0", "bands", "system/runSettings", "system/meshResolution",
                          "system/segmentSettings", "system/bandTimes", "sweep"})
    {
        EXPECT_FALSE(fs::exists(c / f)) << f;
    }
    EXPECT_TRUE(fs::exists(c / "0.orig/U"));
    EXPECT_TRUE(fs::exists(c / "system/controlDict"));
}
