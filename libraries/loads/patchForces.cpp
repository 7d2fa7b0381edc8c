#include "patchForces.hpp"

#include "fvOperators.hpp"
#include "pstream.hpp"

#include <array>
#include <limits>

namespace aqua
{

void patchFaceForces
(
    const VolVectorField& U,
    const VolScalarField& p,
    const GradField<Vector>& gradU,
    const FvPatch& pt,
    const ForceSettings& s,
    std::vector<Vector>& fP,
    std::vector<Vector>& fV
)
{
    const FvMesh& m = U.mesh();
    const label nInt = m.nInternalFaces();
    const auto pb = p.patchValues(pt);
    fP.resize(std::size_t(pt.size));
    fV.resize(std::size_t(pt.size));
    for (label i = 0; i < pt.size; ++i)
    {
        const std::size_t f = std::size_t(pt.start + i);
        const Vector& Sf = m.Sf()[f];
        const Tensor& g = gradU.boundary[f - std::size_t(nInt)];
        Tensor twoSymm = g + transpose(g);
        const double third = trace(twoSymm) / 3.0;
        twoSymm.xx -= third;
        twoSymm.yy -= third;
        twoSymm.zz -= third;
        const Tensor devRhoReff = (-s.rho * s.nu) * twoSymm;
        fP[std::size_t(i)] = s.rho * (pb[std::size_t(i)] - s.pRef) * Sf;
        fV[std::size_t(i)] = dot(Sf, devRhoReff);
    }
}

ForceAndMoment patchForces
(
    const VolVectorField& U,
    const VolScalarField& p,
    const std::vector<std::string>& patches,
    const ForceSettings& s
)
{
    const FvMesh& m = U.mesh();
    const auto gradU = fvc::grad(U);
    ForceAndMoment fm;
    std::vector<Vector> fP, fV;
    for (const auto& name : patches)
    {
        const FvPatch& pt = m.patch(name);
        patchFaceForces(U, p, gradU, pt, s, fP, fV);
        for (label i = 0; i < pt.size; ++i)
        {
            const Vector arm = m.Cf()[std::size_t(pt.start + i)] - s.CofR;
            fm.pressureForce += fP[std::size_t(i)];
            fm.viscousForce += fV[std::size_t(i)];
            fm.pressureMoment += cross(arm, fP[std::size_t(i)]);
            fm.viscousMoment += cross(arm, fV[std::size_t(i)]);
        }
    }
    // In a parallel run: the sums over every process's faces.
    Pstream::sumEach({&fm.pressureForce, &fm.viscousForce, &fm.pressureMoment, &fm.viscousMoment});
    return fm;
}

double patchProbe(const VolScalarField& p, const std::string& patch, const Vector& point)
{
    const FvMesh& m = p.mesh();
    const FvPatch& pt = m.patch(patch);
    double best = std::numeric_limits<double>::max();
    double value = 0;
    for (label i = 0; i < pt.size; ++i)
    {
        const double d = magSqr(m.Cf()[std::size_t(pt.start + i)] - point);
        if (d < best)
        {
            best = d;
            value = p.patchValues(pt)[std::size_t(i)];
        }
    }
    // In a parallel run: the nearest face of all processes' (the lowest rank's on a tie).
    const double nearest = Pstream::min(best);
    const double owner = Pstream::min(best == nearest ? double(Pstream::myProcNo()) : double(Pstream::nProcs()));
    return Pstream::sum(double(Pstream::myProcNo()) == owner ? value : 0.0);
}

} // namespace aqua
