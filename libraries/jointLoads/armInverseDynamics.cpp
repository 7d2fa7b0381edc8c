#include "armInverseDynamics.hpp"

#include "atomicWrite.hpp"
#include "dictionaryIO.hpp"
#include "error.hpp"
#include "hydroLoads.hpp"
#include "hydroLoadsTable.hpp"
#include "jointPower.hpp"
#include "segmentInertialParameters.hpp"

#include <cmath>
#include <ostream>
#include <sstream>

namespace aqua
{

namespace fs = std::filesystem;

namespace
{

//- "volume 0.0321;", "volume 0.0321 [m^3];" or, as scanToMesh writes it (doc/caseFiles.md),
//  the dimensioned "volume [0 3 0 0 0 0 0] 0.0321;" (m^3)
double volumeEntry(const Dictionary& d)
{
    const Entry& e = d.lookupEntry("volume");
    const TokenList& t = e.tokens();
    double v = 0;
    if (!t.empty() && t[0].isPunct('['))
    {
        const Dimensioned<double> dv = e.get<Dimensioned<double>>();
        DimensionSet volume;
        volume.exponents[1] = 3;
        if (!(dv.dimensions == volume))
        {
            e.fail("volume has dimensions " + dv.dimensions.str() + ", expected " + volume.str() + " (m^3)");
        }
        v = dv.value;
    }
    else
    {
        if (t.empty() || !t[0].isNumber()) e.fail("volume must be a number (m^3), e.g. \"volume 0.0321 [m^3];\"");
        if (t.size() > 1 && !t[1].isPunct('[')) e.fail("volume: one number (m^3), optionally followed by [m^3]");
        v = t[0].number();
    }
    if (!(v >= 0)) e.fail("volume must not be negative (m^3)");
    return v;
}

Vector3d eigen(const Vector& v) { return {v.x, v.y, v.z}; }

Vector3d toFrame(const Pose& M, const Vector3d& p)
{
    return M.topLeftCorner<3, 3>().transpose() * (p - M.topRightCorner<3, 1>());
}

} // namespace

ArmSettings readArmSettings(const fs::path& caseDir)
{
    ArmSettings s;
    const fs::path file = caseDir / "system/inverseDynamicsDict";
    s.dictFile = file.string();
    const Dictionary d = readDictionary(file, caseDir);
    s.bodyMass = d.get<double>("bodyMass");
    if (!(s.bodyMass > 0)) d.lookupEntry("bodyMass").fail("bodyMass must be positive (kg)");
    if (d.found("fluidDensity"))
    {
        s.fluidDensity = d.get<double>("fluidDensity");
        if (!(s.fluidDensity > 0)) d.lookupEntry("fluidDensity").fail("fluidDensity must be positive (kg/m^3)");
    }
    else if (fs::exists(caseDir / "constant/transportProperties")
             && readDictionary(caseDir / "constant/transportProperties", caseDir).found("rho"))
    {
        s.fluidDensity = transportDensity(caseDir);
    }
    s.fluidLoads = d.getChoiceOrDefault("fluidLoads", {"hydroLoads", "none"}, "hydroLoads") == "hydroLoads";
    s.hydroLoadsDir = caseDir / d.getOrDefault<std::string>("hydroLoadsDir", "postProcessing/hydroLoads");
    s.segmentVolumesFile = caseDir / d.getOrDefault<std::string>("segmentVolumes", "constant/segmentVolumes");
    const fs::path skeletonFile = caseDir / "constant/skeleton";
    s.skeleton = fs::exists(skeletonFile) ? readSkeleton(readDictionary(skeletonFile, caseDir)) : defaultSkeleton();
    s.armLength = d.getOrDefault<double>("armLength", (s.skeleton.shoulder - s.skeleton.elbow).norm()
                                                      + (s.skeleton.elbow - s.skeleton.wrist).norm());
    if (!(s.armLength > 0)) d.lookupEntry("armLength").fail("armLength must be positive (m)");

    if (const Dictionary* sc = d.findDict("scenarios"))
    {
        for (const Entry& e : sc->entries())
        {
            if (!e.isDict()) e.fail("a scenario is a dictionary: name { gravity (x y z); fluid yes|no; }");
            Scenario x;
            x.name = e.keyword();
            x.gravity = eigen(e.dict().get<Vector>("gravity"));
            x.fluid = e.dict().get<bool>("fluid");
            if (!(x.gravity.norm() > 0)) e.dict().lookupEntry("gravity").fail("gravity must not be zero (m/s^2)");
            s.scenarios.push_back(x);
        }
        if (s.scenarios.empty()) sc->fail("scenarios must hold at least one scenario");
    }
    else
    {
        s.scenarios = {{"waterSupine", Vector3d(-9.81, 0, 0), true},
                       {"waterSitting", Vector3d(0, -9.81, 0), true},
                       {"land", Vector3d(0, -9.81, 0), false}};
    }
    // the segment parameters are read with the model (they need the lengths)
    return s;
}

ChainModel armChainModel(const ArmSettings& s, const fs::path& caseDir, std::ostream& log)
{
    const Dictionary d = readDictionary(s.dictFile, caseDir);
    const std::array<Pose, nSegments> rest = restPoses(s.skeleton);
    const Skeleton& k = s.skeleton;
    auto restOf = [&](Segment seg) -> const Pose& { return rest[static_cast<std::size_t>(seg)]; };
    // distal joint centre of each arm segment's proximal joint, in its rest frame
    const std::array<Vector3d, nArmSegments> proximalJoint = {
        toFrame(restOf(Segment::hand), k.wrist), toFrame(restOf(Segment::forearm), k.elbow),
        toFrame(restOf(Segment::upperArm), k.shoulder)};
    const std::array<double, nArmSegments> lengths = {
        (k.wrist - k.handEnd).norm(), (k.elbow - k.wrist).norm(), (k.shoulder - k.elbow).norm()};
    std::vector<SegmentScaling> scalings;
    for (int i = 0; i < nArmSegments; ++i)
    {
        scalings.push_back({segmentName(armSegments[i]), lengths[i], proximalJoint[i]});
    }
    const Dictionary parameters = d.found("segmentParameters") ? d.subDict("segmentParameters") : [] {
        Dictionary p("segmentParameters");
        p.set("table", std::string("male"));
        return p;
    }();
    const std::vector<InertialParameters> inertia = segmentInertialParameters(parameters, s.bodyMass, scalings, caseDir);

    std::optional<Dictionary> volumes;
    bool needVolumes = false;
    for (const Scenario& x : s.scenarios) needVolumes = needVolumes || x.fluid;
    if (fs::exists(s.segmentVolumesFile)) volumes = readDictionary(s.segmentVolumesFile, caseDir);
    else if (needVolumes)
    {
        throw FatalIOError("no segment volumes file " + s.segmentVolumesFile.string()
                           + " (scanToMesh writes it), which scenarios with fluid yes need for the buoyancy",
                           SourceLocation{s.dictFile, 0, 0}, "segmentVolumes");
    }

    std::vector<ChainSegment> segments;
    std::vector<ChainJoint> joints;
    for (int i = 0; i < nArmSegments; ++i)
    {
        ChainSegment c;
        c.name = segmentName(armSegments[i]);
        c.inertia = inertia[std::size_t(i)];
        if (volumes)
        {
            const Dictionary& v = volumes->subDict(c.name);
            c.volume = volumeEntry(v);
            c.centreOfBuoyancy = toFrame(restOf(armSegments[i]), eigen(v.get<Vector>("centreOfBuoyancy")));
        }
        segments.push_back(c);
        joints.push_back({armJointNames[std::size_t(i)], proximalJoint[std::size_t(i)]});
        log << "    " << c.name << ": length " << lengths[std::size_t(i)] << " m, mass " << c.inertia.mass
            << " kg, volume " << c.volume << " m^3\n";
    }
    return ChainModel(segments, joints, segmentName(Segment::thorax));
}

ArmAnalysis analyseArm(const fs::path& caseDir, std::ostream& log)
{
    ArmAnalysis a;
    a.settings = readArmSettings(caseDir);
    const ArmSettings& s = a.settings;
    log << "Settings: " << s.dictFile << "\n    body mass " << s.bodyMass << " kg, fluid density " << s.fluidDensity
        << " kg/m^3, arm length " << s.armLength << " m, skeleton: " << s.skeleton.source << '\n';
    a.model.emplace(armChainModel(s, caseDir, log));
    const SegmentKinematics K = readKinematicsTables(caseDir / "constant/kinematics");

    bool anyFluid = false;
    for (const Scenario& x : s.scenarios) anyFluid = anyFluid || x.fluid;
    std::vector<HydroLoadsTable> tables;
    double t0 = K.time.front(), t1 = K.time.back();
    if (anyFluid && s.fluidLoads)
    {
        for (const Segment seg : armSegments)
        {
            tables.push_back(readHydroLoads(s.hydroLoadsDir, segmentName(seg)));
            t0 = std::max(t0, tables.back().time.front());
            t1 = std::min(t1, tables.back().time.back());
            log << "    water loads on " << segmentName(seg) << ": " << tables.back().file << " ("
                << tables.back().time.size() << " rows)\n";
        }
        if (!(t1 >= t0))
        {
            throw FatalIOError("the hydroLoads tables' times do not overlap the kinematics' ["
                               + std::to_string(K.time.front()) + ", " + std::to_string(K.time.back()) + "] s",
                               SourceLocation{tables.front().file, 0, 0});
        }
    }
    for (std::size_t i = 0; i < K.nFrames(); ++i)
    {
        if (K.time[i] < t0 - 1e-12 || K.time[i] > t1 + 1e-12) continue;
        a.time.push_back(K.time[i]);
        std::array<BodyMotion, nArmSegments + 1> m;
        for (int j = 0; j <= nArmSegments; ++j)
        {
            const SegmentMotion& sm = K[j < nArmSegments ? armSegments[std::size_t(j)] : Segment::thorax];
            m[std::size_t(j)] = BodyMotion{sm.M[i], sm.W(i), sm.H(i)};
        }
        a.motion.push_back(m);
        std::array<Wrench, nArmSegments> w;
        std::array<double, nArmSegments> P{};
        for (std::size_t j = 0; j < tables.size(); ++j)
        {
            const HydroLoadsSample h = hydroLoadsAt(tables[j], K.time[i]);
            w[j] = Wrench{h.force, h.moment};
            P[j] = h.power;
        }
        a.fluid.push_back(w);
        a.waterPower.push_back(P);
    }
    if (a.time.size() < 2)
    {
        throw FatalError("fewer than two kinematic frames inside the hydroLoads tables' times [" + std::to_string(t0)
                         + ", " + std::to_string(t1) + "] s");
    }
    log << "    " << a.time.size() << " frames from " << a.time.front() << " to " << a.time.back() << " s\n";

    const ChainModel& model = *a.model;
    ChainData data(model);
    for (const Scenario& x : s.scenarios)
    {
        ScenarioResult r;
        r.scenario = x;
        r.environment = Environment{x.gravity, x.fluid ? s.fluidDensity : 0.0};
        r.scales = loadScales(s.bodyMass, x.gravity.norm(), s.armLength);
        const std::array<Wrench, nArmSegments> none{};
        const std::array<double, nArmSegments> noPower{};
        for (std::size_t i = 0; i < a.time.size(); ++i)
        {
            const bool water = x.fluid && s.fluidLoads;
            inverseDynamics(model, data, a.motion[i], water ? std::span<const Wrench>(a.fluid[i]) : std::span<const Wrench>(none),
                            r.environment);
            std::array<JointLoads, nArmSegments> jl;
            std::array<double, nArmSegments> P;
            std::array<Vector3d, nArmSegments> om;
            for (int j = 0; j < nArmSegments; ++j) jl[std::size_t(j)] = data.joints[std::size_t(j)];
            jointPowers(model, data, a.motion[i], P);
            for (int j = 0; j < nArmSegments; ++j)
            {
                om[std::size_t(j)] = jointAngularVelocity(a.motion[i][std::size_t(j)].W, a.motion[i][std::size_t(j) + 1].W);
            }
            r.joints.push_back(jl);
            r.jointPower.push_back(P);
            r.jointOmega.push_back(om);
            r.balance.push_back(powerBalance(model, data, a.motion[i], r.environment,
                                             water ? std::span<const double>(a.waterPower[i]) : std::span<const double>(noPower)));
            r.energy.push_back(chainEnergy(model, a.motion[i], r.environment));
        }
        a.scenarios.push_back(std::move(r));
    }
    return a;
}

void writeInverseDynamics(const ArmAnalysis& a, const fs::path& outDir, std::ostream& log)
{
    AtomicDirectory out(outDir);
    struct Block { std::string name, unit; };
    for (const ScenarioResult& r : a.scenarios)
    {
        const fs::path dir = out.path() / r.scenario.name;
        fs::create_directories(dir);
        for (int j = 0; j < nArmSegments; ++j)
        {
            const std::string joint = armJointNames[std::size_t(j)];
            // the wrenches of one frame, as (name, vector, unit), in the column order
            auto vectors = [&](const JointLoads& l)
            {
                std::vector<std::tuple<std::string, Vector3d, std::string>> v;
                const std::pair<const char*, const Wrench*> frames[] = {
                    {"ics", &l.ics}, {"proximal", &l.proximal}, {"jcs", &l.jcs}, {"jcsOrthogonal", &l.jcsOrthogonal}};
                v.emplace_back("centre", l.centre, "m");
                for (const auto& [f, w] : frames)
                {
                    v.emplace_back(std::string(f) + ".force", w->force, "N");
                    v.emplace_back(std::string(f) + ".moment", w->moment, "N m");
                }
                for (const auto& [f, w] : frames)
                {
                    const Wrench n = normalisedLoads(*w, r.scales);
                    v.emplace_back(std::string(f) + ".force", n.force, "%BW");
                    v.emplace_back(std::string(f) + ".moment", n.moment, "%BW*AL");
                }
                return v;
            };
            const auto first = vectors(r.joints.front()[std::size_t(j)]);
            std::ostringstream dat, sto;
            dat.precision(15);
            sto.precision(15);
            dat << "# AquaID inverseDynamics: " << joint << ", exerted by the proximal segment on the distal one; "
                << "moments about the joint centre\n# scenario " << r.scenario.name << ": gravity ("
                << r.scenario.gravity.transpose() << ") m/s^2, fluid " << (r.scenario.fluid ? "yes" : "no")
                << "; BW " << r.scales.bodyWeight << " N, AL " << r.scales.armLength << " m\n"
                << "# ics: ICS axes; proximal: proximal segment's axes; jcs: non-orthogonal components on (e1 e2 e3); "
                << "jcsOrthogonal: projections on them\n# time [s]";
            sto << r.scenario.name << "_" << joint << "\nversion=1\nnRows=" << a.time.size() << "\nnColumns="
                << 1 + 3 * first.size() << "\ninDegrees=no\nendheader\ntime";
            for (const auto& [name, vec, unit] : first)
            {
                const bool pct = unit[0] == '%';
                for (const char* c : {"x", "y", "z"})
                {
                    dat << '\t' << name << (pct ? "Normalised." : ".") << c << " [" << unit << "]";
                    std::string n = joint + "_" + name + (pct ? "Normalised" : "") + "_" + c;
                    for (char& ch : n) if (ch == '.') ch = '_';
                    sto << '\t' << n;
                }
            }
            dat << '\n';
            sto << '\n';
            for (std::size_t i = 0; i < a.time.size(); ++i)
            {
                dat << a.time[i];
                sto << a.time[i];
                for (const auto& [name, vec, unit] : vectors(r.joints[i][std::size_t(j)]))
                {
                    for (int c = 0; c < 3; ++c)
                    {
                        dat << '\t' << vec[c] + 0.0;
                        sto << '\t' << vec[c] + 0.0;
                    }
                }
                dat << '\n';
                sto << '\n';
            }
            writeFileAtomically(dir / (joint + ".dat"), dat.str());
            writeFileAtomically(dir / (joint + ".sto"), sto.str());
        }
    }
    out.commit();
    log << "Wrote " << a.scenarios.size() << " scenarios x " << nArmSegments << " joints to " << outDir.string() << '\n';
}

} // namespace aqua
