#include "hydroLoads.hpp"

#include "pointsFile.hpp"

#include "dictionaryIO.hpp"
#include "error.hpp"
#include "pstream.hpp"

#include <algorithm>
#include <array>

#include <cmath>
#include <limits>
#include <sstream>

namespace aqua
{

namespace fs = std::filesystem;

namespace
{

Eigen::Vector3d eig(const Vector& v) { return {v.x, v.y, v.z}; }
Vector vec(const Eigen::Vector3d& v) { return {v[0], v[1], v[2]}; }

double scalarEntry(const Dictionary& d, const std::string& key)
{
    const Entry& e = d.lookupEntry(key);
    // plain "rho 1000;" or dimensioned "rho [1 -3 0 0 0 0 0] 1000;"
    if (e.tokens().size() == 1) return e.get<double>();
    return e.get<Dimensioned<double>>().value;
}

} // namespace

double transportDensity(const fs::path& caseDir)
{
    const fs::path file = caseDir / "constant/transportProperties";
    const Dictionary tp = readDictionary(file, caseDir);
    if (!tp.found("rho"))
    {
        tp.fail("no rho (kg/m^3) here: give it as \"rho [1 -3 0 0 0 0 0] 1000;\", or give \"rho rhoInf; "
                "rhoInf 1000;\" in the hydroLoads settings", "rho");
    }
    const double rho = scalarEntry(tp, "rho");
    if (!(rho > 0)) tp.lookupEntry("rho").fail("rho must be positive (kg/m^3)");
    return rho;
}

double transportViscosity(const fs::path& caseDir)
{
    const Dictionary tp = readDictionary(caseDir / "constant/transportProperties", caseDir);
    const double nu = scalarEntry(tp, "nu");
    if (!(nu > 0)) tp.lookupEntry("nu").fail("nu must be positive (kinematic viscosity in m^2/s)");
    return nu;
}

HydroLoadsSettings readHydroLoadsSettings(const Dictionary& d, const fs::path& caseDir)
{
    HydroLoadsSettings s;
    if (const Entry* e = d.find("patches"))
    {
        s.patches = e->get<std::vector<std::string>>();
        s.patchesWhere = e->where();
        if (s.patches.empty()) e->fail("patches must name at least one patch");
    }
    else
    {
        s.patchesWhere = d.where();
    }
    s.body = d.getOrDefault<bool>("body", true);
    s.force.nu = transportViscosity(caseDir);
    if (d.found("rho"))
    {
        d.getChoice("rho", {"rhoInf"});
        s.force.rho = d.get<double>("rhoInf");
        if (!(s.force.rho > 0)) d.lookupEntry("rhoInf").fail("rhoInf must be positive (kg/m^3)");
    }
    else
    {
        s.force.rho = transportDensity(caseDir);
    }
    s.force.pRef = d.getOrDefault<double>("pRef", 0.0);
    s.force.CofR = d.getOrDefault<Vector>("CofR", Vector{});
    const fs::path kin = caseDir / d.getOrDefault<std::string>("kinematics", "constant/kinematics");
    if (fs::exists(kin / "poses.dat"))
    {
        s.kinematics = readKinematicsTables(kin);
        s.kinematicsDir = kin.string();
    }
    else if (d.found("kinematics"))
    {
        d.lookupEntry("kinematics").fail("no kinematics tables (poses.dat) in " + kin.string());
    }
    return s;
}

std::vector<std::string> hydroLoadsPatches(const HydroLoadsSettings& s, const FvMesh& mesh)
{
    std::vector<std::string> all, walls;
    for (const FvPatch& p : mesh.boundary())
    {
        all.push_back(p.name);
        if (p.isWall()) walls.push_back(p.name);
    }
    if (s.patches.empty())
    {
        if (walls.empty())
        {
            throw FatalIOError("the mesh has no wall patch: name the body patches (patches (...);)",
                               s.patchesWhere, "patches", all);
        }
        return walls;
    }
    for (const std::string& name : s.patches)
    {
        if (std::find(all.begin(), all.end(), name) == all.end())
        {
            throw FatalIOError("unknown patch \"" + name + "\"", s.patchesWhere, "patches", all);
        }
        if (name == "body") throw FatalIOError("a patch may not be called \"body\" (the whole body's table)", s.patchesWhere, "patches");
    }
    return s.patches;
}

Vector HydroLoads::centreOfPressure() const
{
    const Vector F = force();
    const double F2 = magSqr(F);
    if (!(F2 > 0))
    {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        return {nan, nan, nan};
    }
    const Vector r0 = cross(F, moment()) / F2;
    return r0 + (dot(centroid - r0, F) / F2) * F;
}

std::vector<HydroLoads> computeHydroLoads
(
    const VolVectorField& U,
    const VolScalarField& p,
    const std::vector<std::string>& patches,
    const HydroLoadsSettings& s,
    double time
)
{
    const FvMesh& m = U.mesh();
    const auto gradU = fvc::grad(U);
    std::optional<std::array<SegmentState, nSegments>> frames;
    if (s.kinematics) frames = kinematicsAt(*s.kinematics, time);

    std::vector<HydroLoads> out;
    HydroLoads body;
    body.name = "body";
    Vector bodyAreaMoment;
    std::vector<Vector> fP, fV;
    for (const std::string& name : patches)
    {
        const FvPatch& pt = m.patch(name);
        patchFaceForces(U, p, gradU, pt, s.force, fP, fV);
        const auto Ub = U.patchValues(pt);
        HydroLoads l;
        l.name = name;
        Vector areaMoment;
        for (label i = 0; i < pt.size; ++i)
        {
            const std::size_t f = std::size_t(pt.start + i);
            const std::size_t k = std::size_t(i);
            const Vector& r = m.Cf()[f];
            l.pressureForce += fP[k];
            l.viscousForce += fV[k];
            l.pressureMoment += cross(r, fP[k]);
            l.viscousMoment += cross(r, fV[k]);
            l.power += dot(fP[k] + fV[k], Ub[k]);
            const double a = m.magSf()[f];
            l.area += a;
            areaMoment += a * r;
        }
        Pstream::sumEach({&l.pressureForce, &l.viscousForce, &l.pressureMoment, &l.viscousMoment, &areaMoment},
                         {&l.power, &l.area});
        l.centroid = l.area > 0 ? areaMoment / l.area : Vector{};
        if (frames)
        {
            for (const Segment seg : allSegments)
            {
                if (segmentName(seg) == name)
                {
                    l.hasFrame = true;
                    l.frame = (*frames)[static_cast<std::size_t>(seg)].M;
                }
            }
        }
        body.pressureForce += l.pressureForce;
        body.viscousForce += l.viscousForce;
        body.pressureMoment += l.pressureMoment;
        body.viscousMoment += l.viscousMoment;
        body.power += l.power;
        body.area += l.area;
        bodyAreaMoment += areaMoment;
        out.push_back(std::move(l));
    }
    if (s.body)
    {
        body.centroid = body.area > 0 ? bodyAreaMoment / body.area : Vector{};
        out.push_back(std::move(body));
    }
    return out;
}

std::vector<std::string> hydroLoadsColumns(const HydroLoads& l)
{
    std::vector<std::string> c{"time [s]"};
    auto v = [&](const std::string& name, const std::string& unit)
    {
        for (const char* k : {"x", "y", "z"}) c.push_back(name + "." + k + " [" + unit + "]");
    };
    v("pressureForce", "N");
    v("viscousForce", "N");
    v("force", "N");
    v("moment", "N m");
    v("momentCofR", "N m");
    c.push_back("power [W]");
    v("centroid", "m");
    v("centreOfPressure", "m");
    if (l.hasFrame)
    {
        v("origin", "m");
        v("momentOrigin", "N m");
        v("scs.force", "N");
        v("scs.momentOrigin", "N m");
        v("scs.centreOfPressure", "m");
    }
    return c;
}

std::string hydroLoadsHeader(const HydroLoads& l, const HydroLoadsSettings& s, const std::string& source)
{
    std::ostringstream os;
    os << "# AquaID hydroLoads: the water's loads on " << (l.name == "body" ? "the whole body" : "patch " + l.name)
       << " (" << source << ")\n"
       << "# rho " << s.force.rho << " kg/m^3, nu " << s.force.nu << " m^2/s, pRef " << s.force.pRef
       << " m^2/s^2; ICS vectors; moment about the ICS origin, momentCofR about CofR (" << s.force.CofR.x << ' '
       << s.force.CofR.y << ' ' << s.force.CofR.z << ") m; power = sum f.U over the faces\n";
    if (l.hasFrame)
    {
        os << "# segment frame M0s from " << s.kinematicsDir << ": origin o, momentOrigin about o (ICS axes); "
           << "scs.*: the same in the segment's axes\n";
    }
    os << '#';
    const auto cols = hydroLoadsColumns(l);
    for (std::size_t i = 0; i < cols.size(); ++i) os << (i ? "\t" : " ") << cols[i];
    os << '\n';
    return os.str();
}

std::string hydroLoadsRow(double time, const HydroLoads& l, const HydroLoadsSettings& s)
{
    std::ostringstream os;
    os.precision(15);
    auto v = [&](const Vector& x) { os << '\t' << x.x + 0.0 << '\t' << x.y + 0.0 << '\t' << x.z + 0.0; };
    os << time;
    v(l.pressureForce);
    v(l.viscousForce);
    v(l.force());
    v(l.moment());
    v(l.momentAbout(s.force.CofR));
    os << '\t' << l.power + 0.0;
    v(l.centroid);
    const Vector cop = l.centreOfPressure();
    v(cop);
    if (l.hasFrame)
    {
        const Eigen::Matrix3d R = l.frame.topLeftCorner<3, 3>();
        const Eigen::Vector3d o = l.frame.topRightCorner<3, 1>();
        const Vector mo = l.momentAbout(vec(o));
        v(vec(o));
        v(mo);
        v(vec(R.transpose() * eig(l.force())));
        v(vec(R.transpose() * eig(mo)));
        v(vec(R.transpose() * (eig(cop) - o)));
    }
    os << '\n';
    return os.str();
}

} // namespace aqua

#include "atomicWrite.hpp"
#include "timeName.hpp"

#include <ostream>

namespace aqua
{

HydroLoadsSettings readStandaloneHydroLoadsSettings(const fs::path& caseDir, std::string& source)
{
    const fs::path dictFile = caseDir / "system/hydroLoadsDict";
    if (fs::exists(dictFile))
    {
        source = dictFile.string();
        return readHydroLoadsSettings(readDictionary(dictFile, caseDir), caseDir);
    }
    const Dictionary controlDict = readDictionary(caseDir / "system/controlDict", caseDir);
    if (const Dictionary* functions = controlDict.findDict("functions"))
    {
        for (const Entry& e : functions->entries())
        {
            if (e.isDict() && e.dict().getOrDefault<std::string>("type", "") == "hydroLoads")
            {
                source = "system/controlDict functions." + e.keyword();
                return readHydroLoadsSettings(e.dict(), caseDir);
            }
        }
    }
    source = "defaults (no system/hydroLoadsDict, no hydroLoads function object)";
    return readHydroLoadsSettings(Dictionary(dictFile.string()), caseDir);
}

void writeHydroLoads
(
    const fs::path& caseDir,
    const std::vector<Instant>& times,
    const fs::path& outDir,
    std::ostream& log
)
{
    if (times.empty()) throw FatalError("no time selected in " + caseDir.string());
    std::string source;
    const HydroLoadsSettings settings = readStandaloneHydroLoadsSettings(caseDir, source);
    log << "Settings: " << source << "\nrho " << settings.force.rho << " kg/m^3, nu " << settings.force.nu << " m^2/s\n";
    if (settings.kinematics) log << "Segment frames from " << settings.kinematicsDir << '\n';
    FvMesh mesh = FvMesh::read(caseDir);
    mesh.setSchemes(FvSchemes(readDictionary(caseDir / "system/fvSchemes", caseDir)));
    const std::vector<std::string> patches = hydroLoadsPatches(settings, mesh);
    std::vector<std::string> text;
    for (const Instant& t : times)
    {
        const fs::path timeDir = caseDir / t.name;
        // A moving mesh writes its points with the fields; a static one has constant/polyMesh only.
        const fs::path pointsFile = fs::exists(timeDir / "polyMesh/points") ? timeDir / "polyMesh/points"
                                                                           : caseDir / "constant/polyMesh/points";
        const std::vector<Vector> points = readPolyMeshPoints(pointsFile);
        if (label(points.size()) != mesh.polyMesh().nPoints())
        {
            throw FatalIOError("The points of time " + t.name + " are " + std::to_string(points.size())
                               + ", the mesh has " + std::to_string(mesh.polyMesh().nPoints()) + ": a mesh of another case?",
                               {pointsFile.string(), 0, 0});
        }
        mesh.resetPoints(points);
        const VolVectorField U = VolVectorField::read("U", mesh, timeDir);
        const VolScalarField p = VolScalarField::read("p", mesh, timeDir);
        const std::vector<HydroLoads> loads = computeHydroLoads(U, p, patches, settings, t.value);
        if (text.empty())
        {
            for (const HydroLoads& l : loads) text.push_back(hydroLoadsHeader(l, settings, "hydroLoads utility"));
        }
        for (std::size_t i = 0; i < loads.size(); ++i) text[i] += hydroLoadsRow(t.value, loads[i], settings);
        const Vector F = loads.back().force();
        log << "Time = " << t.name << ": " << loads.back().name << " force (" << F.x << ' ' << F.y << ' ' << F.z
            << ") N, power " << loads.back().power << " W\n";
    }
    AtomicDirectory out(outDir / times.front().name);
    std::vector<std::string> names = patches;
    if (settings.body) names.push_back("body");
    for (std::size_t i = 0; i < names.size(); ++i) writeFileAtomically(out.path() / (names[i] + ".dat"), text[i]);
    out.commit();
    log << "Wrote " << names.size() << " tables of " << times.size() << " times to " << out.finalPath().string() << '\n';
}

} // namespace aqua
