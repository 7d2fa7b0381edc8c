#include "pisoSolver.hpp"

#include "dictionaryIO.hpp"
#include "fluxProjection.hpp"
#include "pstream.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <sstream>

namespace aqua
{

namespace fs = std::filesystem;

namespace
{

constexpr double vSmall = 1e-300;
constexpr double small = 1e-15;

double readViscosity(const fs::path& caseDir)
{
    const Dictionary tp = readDictionary(caseDir / "constant/transportProperties");
    if (tp.found("transportModel"))
    {
        tp.getChoice("transportModel", {"Newtonian"});
    }
    const auto nu = tp.get<Dimensioned<double>>("nu");
    if (!(nu.value > 0))
    {
        tp.lookupEntry("nu").fail("nu must be positive (kinematic viscosity in m^2/s)");
    }
    const DimensionSet kinematic{{0, 2, -1, 0, 0, 0, 0}};
    if (nu.dimensions != DimensionSet{} && nu.dimensions != kinematic)
    {
        tp.lookupEntry("nu").fail("nu must have the dimensions of kinematic viscosity [0 2 -1 0 0 0 0]");
    }
    return nu.value;
}

//- pisoFoam cases declare a laminar momentum transport; icoFoam cases have none.
bool readLaminarModel(const fs::path& caseDir)
{
    const fs::path file = caseDir / "constant/turbulenceProperties";
    std::error_code ec;
    if (!fs::exists(file, ec)) return false;
    const Dictionary tp = readDictionary(file);
    tp.getChoice("simulationType", {"laminar"});
    if (const Dictionary* lam = tp.findDict("laminar"))
    {
        lam->getChoiceOrDefault("laminarModel", {"Stokes"}, "Stokes");
    }
    return true;
}

template<class Type>
void requireFinite(const VolField<Type>& f, double time, const FvMesh& mesh)
{
    for (std::size_t c = 0; c < f.internal().size(); ++c)
    {
        bool finite = true;
        for (int k = 0; k < FieldType<Type>::nComponents; ++k)
        {
            finite = finite && std::isfinite(FieldType<Type>::component(f.internal()[c], k));
        }
        if (!finite)
        {
            const Vector& x = mesh.C()[c];
            std::ostringstream os;
            os << "The solution diverged: field " << f.name() << " is NaN or Inf at time " << time
               << " in cell " << c << " at (" << x.x << ' ' << x.y << ' ' << x.z
               << "). Reduce deltaT (Courant number) or check the boundary conditions;"
                  " the last written time folder is kept.";
            throw FatalError(os.str());
        }
    }
}

void requireConverging(const std::vector<SolverPerformance>& perf, double time)
{
    for (const auto& sp : perf)
    {
        if (!std::isfinite(sp.finalResidual) || !std::isfinite(sp.initialResidual))
        {
            std::ostringstream os;
            os << "The linear solver for " << sp.fieldName << " diverged at time " << time
               << " (residual " << sp.finalResidual << "); the last written time folder is kept.";
            throw FatalError(os.str());
        }
    }
}

} // namespace

PisoSolver::PisoSolver(Time& runTime, std::ostream& log, const MeshMotionFactories& factories)
:
    runTime_(runTime),
    log_(log)
{
    // The mesh and the time folders are the process's (processorN in a parallel run);
    // system/ and the dictionaries of constant/ are the case's.
    const fs::path caseDir = runTime.caseDir();
    const fs::path globalDir = runTime.globalCaseDir();
    log_ << "Create mesh for time = " << runTime.timeName() << "\n\n";
    mesh_ = std::make_unique<FvMesh>(FvMesh::read(caseDir));
    checkParallel();
    if (Pstream::parRun()) addressing_ = ProcAddressing::read(caseDir, mesh_->polyMesh());
    mesh_->setSchemes(FvSchemes(readDictionary(globalDir / "system/fvSchemes")));
    // In parallel each process moves its own points with the case's motion (meshMotion.hpp)
    motion_ = readMeshMotion(globalDir, mesh_->polyMesh(), factories, addressing_);
    if (motion_)
    {
        log_ << "Selecting dynamicFvMesh: " << motion_->description() << (Pstream::parRun() ? " on process 0" : "") << '\n';
        newPoints_.resize(mesh_->polyMesh().points.size());
        motion_->placePoints(runTime.value(), newPoints_);
        mesh_->resetPoints(newPoints_);
    }
    fvSolution_ = readDictionary(globalDir / "system/fvSolution");
    readControls();

    log_ << "Reading transportProperties\n";
    nu_ = readViscosity(globalDir);
    pisoFoamStress_ = readLaminarModel(globalDir);
    log_ << "Selecting " << (pisoFoamStress_ ? "laminar (Stokes) momentum transport, as pisoFoam" : "the momentum equation of icoFoam")
         << "; nu = " << nu_ << " m^2/s\n";

    const fs::path timeDir = runTime.timePath();
    log_ << "Reading field p\n";
    p_ = std::make_unique<VolScalarField>(VolScalarField::read("p", *mesh_, timeDir));
    log_ << "Reading field U\n";
    U_ = std::make_unique<VolVectorField>(VolVectorField::read("U", *mesh_, timeDir));
    p_->evaluateCoupled();      // processor patches: the neighbours' values (nothing in serial)
    U_->evaluateCoupled();
    std::error_code ec;
    // Old time levels written with the fields (second-order backward) make a restart
    // continue exactly as the uninterrupted run.
    if (fs::exists(timeDir / "U_0", ec))
    {
        log_ << "Reading old-time field U_0\n";
        U_->setOldTime(VolVectorField::read("U_0", *mesh_, timeDir));
    }
    if (fs::exists(timeDir / "phi", ec))
    {
        log_ << "Reading face flux field phi\n";
        phi_ = std::make_unique<SurfaceScalarField>(SurfaceScalarField::read("phi", *mesh_, timeDir));
        if (fs::exists(timeDir / "phi_0", ec))
        {
            log_ << "Reading old-time face flux phi_0\n";
            SurfaceScalarField phi0 = SurfaceScalarField::read("phi_0", *mesh_, timeDir);
            phi_->old = std::make_unique<SurfaceScalarField>(std::move(phi0));
        }
    }
    else
    {
        log_ << "Calculating face flux field phi\n";
        phi_ = std::make_unique<SurfaceScalarField>("phi", *mesh_, DimensionSet{{0, 3, -1, 0, 0, 0, 0}});
        phi_->values = fvc::flux(*U_);
    }

    if (motion_)
    {
        // written with the fields, as pimpleFoam does, so that a restart continues exactly
        if (fs::exists(timeDir / "Uf", ec))
        {
            log_ << "Reading face velocity Uf\n";
            Uf_ = std::make_unique<SurfaceField<Vector>>(SurfaceField<Vector>::read("Uf", *mesh_, timeDir));
        }
        else
        {
            log_ << "Constructing face velocity Uf\n";
            Uf_ = std::make_unique<SurfaceField<Vector>>("Uf", *mesh_, U_->dimensions());
            Uf_->values = fvc::interpolate(*U_);
        }
    }

    // Reference level of p when no boundary fixes it (setRefCell)
    if (p_->needReference())
    {
        const Dictionary& piso = fvSolution_.subDict("PISO");
        if (piso.found("pRefCell"))
        {
            const auto c = piso.get<std::int64_t>("pRefCell");
            const long long nCells = Pstream::sum((long long)mesh_->nCells());
            if (c < 0 || c >= nCells)
            {
                piso.lookupEntry("pRefCell").fail("pRefCell " + std::to_string(c) + " is not a cell of the mesh (0 to "
                                                  + std::to_string(nCells - 1) + ")");
            }
            pRefCell_ = Pstream::parRun() ? localCell(c) : label(c);
        }
        else if (piso.found("pRefPoint"))
        {
            pRefCell_ = mesh_->findNearestCell(piso.get<Vector>("pRefPoint"));
            if (Pstream::parRun())
            {
                // The nearest cell centre of all processes (the lowest rank on a tie)
                const Vector x = piso.get<Vector>("pRefPoint");
                const double d = pRefCell_ < 0 ? 1e300 : magSqr(mesh_->C()[std::size_t(pRefCell_)] - x);
                const double dMin = Pstream::min(d);
                const double winner = Pstream::min(d == dMin ? double(Pstream::myProcNo()) : 1e300);
                if (double(Pstream::myProcNo()) != winner) pRefCell_ = -1;
            }
        }
        else
        {
            piso.fail("No boundary fixes p, so PISO needs pRefCell or pRefPoint (and pRefValue) to set its level", "pRefCell");
        }
        pRefValue_ = piso.get<double>("pRefValue");
    }
    log_ << '\n';
    startTime_ = runTime.value();
}

void PisoSolver::checkParallel() const
{
    if (Pstream::parRun()) return;
    for (const auto& p : mesh_->boundary())
    {
        if (p.type == "processor")
        {
            throw FatalError
            (
                "The mesh of " + runTime_.caseDir().string() + " has the processor patch " + p.name
              + ": it is one subdomain of a decomposed case. Run the case in parallel (mpirun -np N pisoFoamLike "
                "-parallel -case <case>) or run the undecomposed case"
            );
        }
    }
}

label PisoSolver::localCell(std::int64_t globalCell) const
{
    // cellProcAddressing (decomposeCase): the case's cell of every cell of this process
    const std::vector<label>& addressing = addressing_.cells;
    label local = -1;
    for (std::size_t c = 0; c < addressing.size(); ++c)
    {
        if (addressing[c] == globalCell) local = label(c);
    }
    if (Pstream::sum((long long)(local >= 0 ? 1 : 0)) != 1)
    {
        throw FatalError("pRefCell " + std::to_string(globalCell) + " is not on exactly one process: check the "
                         "processor folders' cellProcAddressing (decomposeCase)");
    }
    return local;
}

void PisoSolver::readControls()
{
    const Dictionary& piso = fvSolution_.subDict("PISO");
    nCorrectors_ = piso.getOrDefault<int>("nCorrectors", 1);
    nNonOrthCorrectors_ = piso.getOrDefault<int>("nNonOrthogonalCorrectors", 0);
    momentumPredictor_ = piso.getOrDefault<bool>("momentumPredictor", true);
    correctPhi_ = piso.getOrDefault<bool>("correctPhi", true);
    if (nCorrectors_ < 1) piso.lookupEntry("nCorrectors").fail("nCorrectors must be at least 1");
    if (nNonOrthCorrectors_ < 0) piso.lookupEntry("nNonOrthogonalCorrectors").fail("nNonOrthogonalCorrectors must be 0 or more");
}

std::pair<double, double> PisoSolver::courantNumber() const
{
    return courantNumberOf(phi_->values);
}

std::pair<double, double> PisoSolver::meshCourantNumber() const
{
    if (!mesh_->moving()) return {0, 0};
    return courantNumberOf(mesh_->phi());
}

std::pair<double, double> PisoSolver::courantNumberOf(const std::vector<double>& faceFlux) const
{
    const FvMesh& m = *mesh_;
    std::vector<double> magPhi(faceFlux.size());
    for (std::size_t f = 0; f < magPhi.size(); ++f) magPhi[f] = std::abs(faceFlux[f]);
    const std::vector<double> sumPhi = fvc::surfaceSum(magPhi, m);
    double maxRatio = 0, sum = 0, volume = 0;
    for (std::size_t c = 0; c < sumPhi.size(); ++c)
    {
        maxRatio = std::max(maxRatio, sumPhi[c] / m.V()[c]);
        sum += sumPhi[c];
        volume += m.V()[c];
    }
    Pstream::sumEach({&sum, &volume});
    maxRatio = Pstream::max(maxRatio);
    const double dt = runTime_.deltaT();
    return {0.5 * (sum / volume) * dt, 0.5 * maxRatio * dt};
}

BoundaryContext PisoSolver::boundaryContext() const
{
    return {runTime_.value(), phi_.get(), motion_ ? &meshPhiU_ : nullptr};
}

void PisoSolver::moveMesh()
{
    FvMesh& m = *mesh_;
    motion_->placePoints(runTime_.value(), newPoints_);
    const label bad = m.movePoints(newPoints_);
    if (bad >= 0)
    {
        const Vector& x = m.C()[std::size_t(bad)];
        std::ostringstream os;
        os << "The mesh motion inverts cell " << bad << " at time " << runTime_.timeName() << " (volume "
           << m.V()[std::size_t(bad)] << " m^3, centre (" << x.x << ' ' << x.y << ' ' << x.z
           << ")). Check the motion (animateBoundary's quality report) or shorten the time range;"
              " the last written time folder is kept.";
        throw FatalError(os.str());
    }
    meshPhiU_ = fvc::meshPhi(*U_);
    if (correctPhi_) correctPhi();
    const auto [meanCo, maxCo] = meshCourantNumber();
    log_ << "Mesh Courant Number mean: " << meanCo << " max: " << maxCo << '\n';
}

void PisoSolver::correctPhi()
{
    // pimpleFoam's correctPhi (CorrectPhi with rAUf = 1 s): the absolute flux of the face
    // velocity through the moved faces, the wall fluxes of the moved fixed-value patches, then
    // a projection onto div(phi) = 0 (pcorr, zero gradient where p has none fixed), then
    // relative to the mesh motion.
    const FvMesh& m = *mesh_;
    const auto& Sf = m.Sf();
    std::vector<double>& phi = phi_->values;
    for (std::size_t f = 0; f < Sf.size(); ++f) phi[f] = dot(Sf[f], Uf_->values[f]);
    U_->correctBoundaryConditions(boundaryContext());
    for (const auto& pt : m.boundary())
    {
        if (pt.isEmpty())
        {
            std::fill(phi.begin() + pt.start, phi.begin() + pt.start + pt.size, 0.0);
            continue;
        }
        if (!U_->patchField(pt.index).fixesValue()) continue;
        const auto ub = U_->patchValues(pt);
        for (label i = 0; i < pt.size; ++i) phi[std::size_t(pt.start + i)] = dot(Sf[std::size_t(pt.start + i)], ub[std::size_t(i)]);
    }
    if (!pcorr_) pcorr_ = std::make_unique<VolScalarField>(makeProjectionField(*p_));
    if (p_->needReference())
    {
        fvc::makeRelative(phi, *U_);
        adjustPhi(phi);
        fvc::makeAbsolute(phi, *U_);
    }
    std::fill(pcorr_->internal().begin(), pcorr_->internal().end(), 0.0);
    pcorr_->evaluateBoundaries();
    const Dictionary& solvers = fvSolution_.subDict("solvers");
    const Dictionary& controls = solvers.found("pcorrFinal") ? solvers.subDict("pcorrFinal") : solvers.subDict("pcorr");
    requireConverging(removeDivergence(phi, *pcorr_, controls, nNonOrthCorrectors_, log_), runTime_.value());
    continuityErrors();
    fvc::makeRelative(phi, *U_);
}

void PisoSolver::correctUf()
{
    // Uf = interpolate(U) with its normal component from the absolute flux (fvc::correctUf)
    const FvMesh& m = *mesh_;
    Uf_->values = fvc::interpolate(*U_);
    for (std::size_t f = 0; f < Uf_->values.size(); ++f)
    {
        const Vector n = m.Sf()[f] / m.magSf()[f];
        Uf_->values[f] += (phi_->values[f] / m.magSf()[f] - dot(n, Uf_->values[f])) * n;
    }
}

void PisoSolver::run(const std::function<void()>& afterStep)
{
    wallStart_ = std::chrono::steady_clock::now();
    log_ << "Starting time loop\n\n";
    while (runTime_.run())
    {
        step();
        if (afterStep) afterStep();
    }
    log_ << "End\n";
}

void PisoSolver::step()
{
    if (wallStart_ == std::chrono::steady_clock::time_point{}) wallStart_ = std::chrono::steady_clock::now();
    if (runTime_.adjustTimeStep())
    {
        runTime_.adjustDeltaT(courantNumber().second);
    }
    ++runTime_;
    log_ << "Time = " << runTime_.timeName() << "\n\n";
    mesh_->setTimeStep(runTime_.deltaT(), runTime_.deltaT0());
    U_->storeOldTime();
    phi_->storeOldTime();

    const auto [meanCo, maxCo] = courantNumber();
    log_ << "Courant Number mean: " << meanCo << " max: " << maxCo << '\n';
    if (motion_)
    {
        Uf_->storeOldTime();
        moveMesh();
    }

    const BoundaryContext ctx = boundaryContext();
    U_->correctBoundaryConditions(ctx);
    p_->correctBoundaryConditions(ctx);

    momentumPredictor();
    for (int corr = 1; corr <= nCorrectors_; ++corr)
    {
        pressureCorrector(corr);
    }
    checkFinite();
    write();
    log_ << runTime_.executionTimeReport() << "\n";
    logProgress();
    // Flushed at the end of every step, as OpenFOAM's endl does: `tail -f log` follows the run.
    log_ << '\n' << std::flush;
}

void PisoSolver::momentumPredictor()
{
    FvMesh& m = *mesh_;
    VolVectorField& U = *U_;
    const std::string nuName = pisoFoamStress_ ? "nuEff" : "nu";
    FvMatrix<Vector> UEqn = fvm::ddt(U) + fvm::div(*phi_, U) - fvm::laplacian(nu_, U, "laplacian(" + nuName + ",U)");
    if (pisoFoamStress_)
    {
        // divDevReff(U) = -div(nuEff dev2(T(grad(U)))) - laplacian(nuEff, U)
        const auto gradU = fvc::grad(U);
        std::vector<Tensor> cells(gradU.internal.size()), bnd(gradU.boundary.size());
        for (std::size_t c = 0; c < cells.size(); ++c) cells[c] = nu_ * dev2(transpose(gradU.internal[c]));
        for (std::size_t b = 0; b < bnd.size(); ++b) bnd[b] = nu_ * dev2(transpose(gradU.boundary[b]));
        m.schemes().div("div((nuEff*dev2(T(grad(U)))))");   // the scheme must exist (Gauss linear)
        std::vector<Vector> divStress = fvc::divTensor(cells, bnd, m);
        for (auto& v : divStress) v = -1.0 * v;
        UEqn.addExplicit(divStress);
    }
    UEqn_ = std::move(UEqn);
    if (momentumPredictor_)
    {
        // solve(UEqn == -grad(p)), keeping UEqn itself for the pressure correctors
        const auto gradp = fvc::grad(*p_);
        std::vector<Vector> minusGradp(gradp.internal.size());
        for (std::size_t c = 0; c < minusGradp.size(); ++c) minusGradp[c] = -1.0 * gradp.internal[c];
        const std::vector<Vector> source = UEqn_->source();
        UEqn_->equate(minusGradp);
        const auto perf = UEqn_->solve(fvSolution_.subDict("solvers").subDict("U"), log_);
        UEqn_->source() = source;
        requireConverging(perf, runTime_.value());
        U.correctBoundaryConditions(boundaryContext());
    }
    // The flux correction depends on the old time levels only: once per step.
    ddtCorr_ = motion_ ? fvc::ddtCorr(U, *Uf_) : fvc::ddtCorr(U, *phi_);
}

void PisoSolver::pressureCorrector(int corr)
{
    FvMesh& m = *mesh_;
    VolVectorField& U = *U_;
    VolScalarField& p = *p_;
    const FvMatrix<Vector>& UEqn = *UEqn_;
    const std::size_t nC = std::size_t(m.nCells());

    // rAU and HbyA (boundary values of both extrapolated from the cells)
    std::vector<double> rAU = UEqn.A();
    for (auto& a : rAU) a = 1.0 / a;
    const std::vector<Vector> H = UEqn.H();
    VolVectorField HbyA("HbyA", m, U.dimensions());
    for (std::size_t c = 0; c < nC; ++c) HbyA.internal()[c] = rAU[c] * H[c];
    for (const auto& pt : m.boundary())
    {
        if (pt.isEmpty()) continue;
        auto hb = HbyA.patchValues(pt);
        const auto ub = U.patchValues(pt);
        const bool constrained = !U.patchField(pt.index).assignable();
        for (label i = 0; i < pt.size; ++i)
        {
            hb[std::size_t(i)] = constrained ? ub[std::size_t(i)] : HbyA.patchInternal(pt, i);
        }
    }
    HbyA.evaluateCoupled();     // processor patches: the neighbours' HbyA
    const std::vector<double> rAUf = fvc::interpolate(rAU, m);
    std::vector<double> phiHbyA = fvc::flux(HbyA);
    for (std::size_t f = 0; f < phiHbyA.size(); ++f) phiHbyA[f] += rAUf[f] * ddtCorr_[f];
    if (motion_ && p.needReference())
    {
        fvc::makeRelative(phiHbyA, U);
        adjustPhi(phiHbyA);
        fvc::makeAbsolute(phiHbyA, U);
    }
    else
    {
        adjustPhi(phiHbyA);
    }
    constrainPressure(phiHbyA, rAUf);

    const std::vector<double> divPhiHbyA = fvc::div(phiHbyA, m);
    for (int nonOrth = 0; nonOrth <= nNonOrthCorrectors_; ++nonOrth)
    {
        FvMatrix<double> pEqn = fvm::laplacian(rAUf, p, "laplacian((1|A(U)),p)") == divPhiHbyA;
        pEqn.setReference(pRefCell_, pRefValue_);
        const bool finalInner = corr == nCorrectors_ && nonOrth == nNonOrthCorrectors_;
        const Dictionary& controls = fvSolution_.subDict("solvers").subDict(finalInner ? "pFinal" : "p");
        requireConverging(pEqn.solve(controls, log_), runTime_.value());
        if (nonOrth == nNonOrthCorrectors_)
        {
            const std::vector<double> pFlux = pEqn.flux();
            for (std::size_t f = 0; f < phiHbyA.size(); ++f) phi_->values[f] = phiHbyA[f] - pFlux[f];
            for (const auto& pt : m.boundary())
            {
                if (pt.isEmpty()) std::fill(phi_->values.begin() + pt.start, phi_->values.begin() + pt.start + pt.size, 0.0);
            }
        }
    }
    continuityErrors();

    const auto gradp = fvc::grad(p);
    for (std::size_t c = 0; c < nC; ++c) U.internal()[c] = HbyA.internal()[c] - rAU[c] * gradp.internal[c];
    U.correctBoundaryConditions(boundaryContext());
    if (motion_)
    {
        correctUf();
        fvc::makeRelative(phi_->values, U);
    }
}

void PisoSolver::adjustPhi(std::vector<double>& phiHbyA) const
{
    if (!p_->needReference()) return;
    const FvMesh& m = *mesh_;
    double massIn = 0, fixedMassOut = 0, adjustableMassOut = 0;
    auto adjustable = [&](const FvPatch& pt)
    {
        const auto& pf = U_->patchField(pt.index);
        return !pf.fixesValue() || pf.type() == "inletOutlet";
    };
    for (const auto& pt : m.boundary())
    {
        if (pt.isEmpty() || pt.isProcessor()) continue;
        for (label i = 0; i < pt.size; ++i)
        {
            const double f = phiHbyA[std::size_t(pt.start + i)];
            if (f < 0) massIn -= f;
            else if (adjustable(pt)) adjustableMassOut += f;
            else fixedMassOut += f;
        }
    }
    double totalFlux = vSmall;
    for (label f = 0; f < m.nInternalFaces(); ++f) totalFlux += std::abs(phiHbyA[std::size_t(f)]);
    Pstream::sumEach({&massIn, &fixedMassOut, &adjustableMassOut, &totalFlux});
    if (std::abs(adjustableMassOut) > vSmall && std::abs(adjustableMassOut) / totalFlux > small)
    {
        const double massCorr = (massIn - fixedMassOut) / adjustableMassOut;
        for (const auto& pt : m.boundary())
        {
            if (pt.isEmpty() || pt.isProcessor() || !adjustable(pt)) continue;
            for (label i = 0; i < pt.size; ++i)
            {
                double& f = phiHbyA[std::size_t(pt.start + i)];
                if (f > 0) f *= massCorr;
            }
        }
    }
    else if (std::abs(massIn - fixedMassOut) / totalFlux > 1e-8)
    {
        std::ostringstream os;
        os << "Continuity error cannot be removed by adjusting the outflow: check the velocity boundary "
              "conditions. Total flux " << totalFlux << ", specified inflow " << massIn
           << ", specified outflow " << fixedMassOut << ", adjustable outflow " << adjustableMassOut;
        throw FatalError(os.str());
    }
}

void PisoSolver::constrainPressure(const std::vector<double>& phiHbyA, const std::vector<double>& rAUf)
{
    const FvMesh& m = *mesh_;
    for (const auto& pt : m.boundary())
    {
        if (pt.isEmpty() || !p_->patchField(pt.index).isFixedFluxPressure()) continue;
        std::vector<double> g(std::size_t(pt.size));
        const auto ub = U_->patchValues(pt);
        for (label i = 0; i < pt.size; ++i)
        {
            const std::size_t f = std::size_t(pt.start + i);
            g[std::size_t(i)] = (phiHbyA[f] - dot(m.Sf()[f], ub[std::size_t(i)])) / (m.magSf()[f] * rAUf[f]);
        }
        p_->patchField(pt.index).setGradient(g);
        p_->patchField(pt.index).evaluate(*p_);
    }
}

void PisoSolver::continuityErrors()
{
    const FvMesh& m = *mesh_;
    const std::vector<double> contErr = fvc::div(phi_->values, m);
    double sumLocal = 0, global = 0, volume = 0;
    for (std::size_t c = 0; c < contErr.size(); ++c)
    {
        sumLocal += std::abs(contErr[c]) * m.V()[c];
        global += contErr[c] * m.V()[c];
        volume += m.V()[c];
    }
    Pstream::sumEach({&sumLocal, &global, &volume});
    const double dt = runTime_.deltaT();
    sumLocal = dt * sumLocal / volume;
    global = dt * global / volume;
    cumulativeContErr_ += global;
    log_ << "time step continuity errors : sum local = " << sumLocal << ", global = " << global
         << ", cumulative = " << cumulativeContErr_ << '\n';
}

void PisoSolver::checkFinite() const
{
    requireFinite(*U_, runTime_.value(), *mesh_);
    requireFinite(*p_, runTime_.value(), *mesh_);
}

void PisoSolver::write()
{
    if (!runTime_.writeTime()) return;
    AtomicDirectory dir = runTime_.beginWrite();
    const WriteOptions opts = runTime_.writeOptions();
    U_->write(dir.path(), opts);
    p_->write(dir.path(), opts);
    phi_->write(dir.path(), opts);
    if (motion_)
    {
        writeMovedPoints(dir.path(), mesh_->polyMesh().points, opts);
        Uf_->write(dir.path(), opts);
    }
    if (mesh_->schemes().ddt("ddt(U)") == DdtKind::backward && U_->nOldTimes() > 0)
    {
        // The previous time level, for an exact restart (OpenFOAM writes U_0 and phi_0 too).
        VolVectorField U0 = U_->oldTime();
        U0.setName("U_0");
        U0.write(dir.path(), opts);
        SurfaceScalarField phi0 = phi_->oldTime();
        phi0.name = "phi_0";
        phi0.write(dir.path(), opts);
    }
    runTime_.commitWrite(dir);
}

void PisoSolver::logProgress()
{
    const double total = runTime_.endTime() - startTime_;
    const double done = runTime_.value() - startTime_;
    const double fraction = total > 0 ? std::min(1.0, done / total) : 1.0;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart_).count();
    const double eta = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0;
    std::ostringstream os;
    os.setf(std::ios::fixed);
    os.precision(1);
    os << "Progress: " << 100 * fraction << " % (time " << runTime_.timeName() << " of " << runTime_.timeName(runTime_.endTime())
       << " s), ETA " << eta << " s";
    log_ << os.str() << '\n';
}

} // namespace aqua
