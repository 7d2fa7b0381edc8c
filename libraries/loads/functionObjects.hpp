// Run-time monitoring from controlDict's `functions` dictionary, read with OpenFOAM's syntax
// so that OpenFOAM cases keep their monitoring:
//
//     functions
//     {
//         forces1  { type forces;      patches (cylinder); rho rhoInf; rhoInf 1; CofR (0 0 0); }
//         coeffs1  { type forceCoeffs; patches (cylinder); rho rhoInf; rhoInf 1; CofR (0.2 0.2 0);
//                    liftDir (0 1 0); dragDir (1 0 0); pitchAxis (0 0 1);
//                    magUInf 0.2; lRef 0.1; Aref 0.001; }
//         probes1  { type patchProbes; patch cylinder; fields (p); probeLocations ((0.15 0.2 0)); }
//         hydroLoads { type hydroLoads; patches (upperArm forearm hand); }   (hydroLoads.hpp)
//     }
//
// Each writes a tab-separated table under postProcessing/<name>/<startTime>/ at every time
// step (forces: force.dat and moment.dat; forceCoeffs: coefficient.dat; patchProbes: p;
// hydroLoads: <patch>.dat and body.dat),
// with '#' header lines naming the columns. Other types are reported as ignored.
#pragma once

#include "patchForces.hpp"

#include <filesystem>
#include <fstream>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace aqua
{

class FunctionObject
{
public:
    virtual ~FunctionObject() = default;
    virtual void execute(double time, const VolVectorField& U, const VolScalarField& p) = 0;
};

class FunctionObjectList
{
public:
    //- Read controlDict's `functions` (if any); `nu` is the kinematic viscosity (m^2/s).
    FunctionObjectList
    (
        const Dictionary& controlDict,
        const std::filesystem::path& caseDir,
        const std::string& startTimeName,
        double nu,
        std::ostream& log
    );

    //- Execute every function object at the end of a time step.
    void execute(double time, const VolVectorField& U, const VolScalarField& p);

    std::size_t size() const { return objects_.size(); }

private:
    std::vector<std::unique_ptr<FunctionObject>> objects_;
};

} // namespace aqua
