// A tiny synthetic case for the inverseDynamics and jointWork tests: processKinematics' analytic
// scaption (10 -> 120 degrees in the scapular plane, by default period 2 s, 4 s at 50 Hz), segment volumes,
// and hydroLoads tables at the kinematic frames whose power is that of their wrench on the moving
// segment (F . v_0 + M_0 . omega), as a real CFD run's would be.
#pragma once

#include "chainModel.hpp"
#include "readKinematicsTables.hpp"
#include "testHelpers.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

namespace aqua::test
{

inline const std::string foamHeader(const std::string& object)
{
    return "FoamFile { version 2.0; format ascii; class dictionary; object " + object + "; }\n";
}

//- The water's force on arm segment k (0 hand, 1 forearm, 2 upperArm) at t (N, ICS).
inline Eigen::Vector3d syntheticForce(int k, double t)
{
    const double pi = std::numbers::pi;
    return (k + 1) * Eigen::Vector3d(std::sin(pi * t), 0.5 + 0.2 * std::cos(pi * t), 0.1);
}

//- Its moment about the ICS origin (N m).
inline Eigen::Vector3d syntheticMoment(int k, double t)
{
    return Eigen::Vector3d(0.05 * std::sin(t), -0.02 * (k + 1), 0.03 * std::cos(3 * t));
}

//- period and duration in s.
inline void makeArmCase
(
    const std::filesystem::path& c,
    const std::string& inverseDynamicsDict = "bodyMass 70;\nfluidDensity 1000;\n",
    double period = 2,
    double duration = 4
)
{
    writeText(c / "system/kinematicsDict", foamHeader("kinematicsDict") +
        "source scaption;\nscaption { minElevation 10; maxElevation 120; planeAngle 30; period " + std::to_string(period)
        + "; duration " + std::to_string(duration) + "; rate 50; }\n");
    const CommandResult r = run(std::string(AQUA_BIN_DIR) + "/processKinematics -case " + c.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    writeText(c / "system/inverseDynamicsDict", foamHeader("inverseDynamicsDict") + inverseDynamicsDict);
    writeText(c / "constant/segmentVolumes", foamHeader("segmentVolumes") +
        "upperArm { volume 0.0018 [m^3]; centreOfBuoyancy (0.01 1.27 0.19); }\n"
        "forearm  { volume 0.0011; centreOfBuoyancy (0.0 0.98 0.18); }\n"
        "hand     { volume [0 3 0 0 0 0 0] 0.0004; centreOfBuoyancy (0 0.76 0.18); }\n"
        "body     { volume 0.07; centreOfBuoyancy (0 1 0); }\n");
    const SegmentKinematics K = readKinematicsTables(c / "constant/kinematics");
    const Segment segs[3] = {Segment::hand, Segment::forearm, Segment::upperArm};
    for (int k = 0; k < 3; ++k)
    {
        std::ostringstream os;
        os.precision(17);
        os << "# synthetic water loads\n# time [s]\tforce.x [N]\tforce.y [N]\tforce.z [N]\tmoment.x [N m]\tmoment.y [N m]"
              "\tmoment.z [N m]\tpower [W]\n";
        for (std::size_t i = 0; i < K.nFrames(); ++i)
        {
            const double t = K.time[i];
            const SegmentMotion& m = K[segs[k]];
            const Eigen::Vector3d o = m.M[i].topRightCorner<3, 1>();
            const Eigen::Vector3d v0 = m.velocity[i] - m.omega[i].cross(o);
            const Eigen::Vector3d F = syntheticForce(k, t), M = syntheticMoment(k, t);
            os << t << '\t' << F[0] << '\t' << F[1] << '\t' << F[2] << '\t' << M[0] << '\t' << M[1] << '\t' << M[2] << '\t'
               << F.dot(v0) + M.dot(m.omega[i]) << '\n';
        }
        writeText(c / "postProcessing/hydroLoads/0" / (std::string(segmentName(segs[k])) + ".dat"), os.str());
    }
}

//- Newton's law for the whole arm at frame i: the shoulder force that makes
//  sum of m a_C = F_S + sum (m g - rho V g + water force); rho = 0 on land, water forces if `water`.
inline Eigen::Vector3d armShoulderForce
(
    const ChainModel& model,
    const SegmentKinematics& K,
    std::size_t i,
    const Eigen::Vector3d& g,
    double rho,
    bool water
)
{
    const Segment segs[3] = {Segment::hand, Segment::forearm, Segment::upperArm};
    Eigen::Vector3d F = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k)
    {
        const ChainSegment& s = model.segment(k);
        const SegmentMotion& m = K[segs[k]];
        const Eigen::Vector4d cS(s.inertia.centreOfMass[0], s.inertia.centreOfMass[1], s.inertia.centreOfMass[2], 1);
        F += s.inertia.mass * ((m.H(i) * (m.M[i] * cS)).head<3>() - g) + rho * s.volume * g;
        if (water) F -= syntheticForce(k, K.time[i]);
    }
    return F;
}

//- Columns of a '#'-headed table by name, and its rows.
struct NamedTable
{
    std::vector<std::string> columns;
    std::vector<std::vector<double>> rows;
    std::size_t col(const std::string& name) const
    {
        for (std::size_t i = 0; i < columns.size(); ++i) if (columns[i] == name) return i;
        ADD_FAILURE() << "no column " << name;
        return 0;
    }
};

inline NamedTable readNamedTable(const std::filesystem::path& file)
{
    NamedTable t;
    std::istringstream is(readText(file));
    std::string line, header;
    while (std::getline(is, line))
    {
        if (line.empty()) continue;
        if (line[0] == '#') { header = line.substr(2); continue; }
        std::istringstream ls(line);
        std::vector<double> row;
        std::string f;
        while (std::getline(ls, f, '\t')) row.push_back(f == "nan" || f == "-nan" ? NAN : std::stod(f));
        t.rows.push_back(row);
    }
    std::istringstream hs(header);
    std::string c;
    while (std::getline(hs, c, '\t')) t.columns.push_back(c);
    return t;
}

//- The mean of (scenario, quantity, joint) in jointWork's summary.dat (a failure if absent).
inline double summaryValue(const std::filesystem::path& file, const std::string& scenario,
                           const std::string& quantity, const std::string& joint)
{
    std::istringstream is(readText(file));
    std::string line;
    while (std::getline(is, line))
    {
        std::istringstream ls(line);
        std::string s, q, j, mean;
        std::getline(ls, s, '\t');
        std::getline(ls, q, '\t');
        std::getline(ls, j, '\t');
        std::getline(ls, mean, '\t');
        if (s == scenario && q == quantity && j == joint) return std::stod(mean);
    }
    ADD_FAILURE() << "no " << scenario << " " << quantity << " " << joint << " in " << file;
    return NAN;
}

} // namespace aqua::test
