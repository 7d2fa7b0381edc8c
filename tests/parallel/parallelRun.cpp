// pisoFoamLike -parallel: the icoFoam cavity decomposed in 2 (simple, scotch; on this square
// mesh Scotch cuts where simple does) and in 3 (scotch), run by `mpirun -np N pisoFoamLike
// -parallel` and reconstructed, equals the serial run of the same case (relative L2 of U and
// p below 1e-6 with solver tolerances of 1e-12); also on a
// distorted (non-orthogonal) cavity with linearUpwind or limitedLinearV, least-squares and
// limited gradients, corrected or limited Laplacians, pisoFoam's stress term, PBiCGStab and
// DILUGaussSeidel, whose processor faces use every coupled path (neighbour gradients,
// non-orthogonal corrections, upwind corrections, the interpolated stress). A bad parallel
// invocation is a clear error: no mpirun, no processor folders, GAMG, a processor mesh run
// serially. Function objects write the serial run's tables. (Moving meshes:
// parallelMovingMesh.cpp.)
#include "parallel/parallelRunHelpers.hpp"
#include "polyMesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <sstream>

namespace fs = std::filesystem;
using namespace aqua;
using namespace aqua::test;

namespace
{

struct Variant
{
    std::string name;
    std::string method;         // decomposeParDict
    bool distorted = false;     // interior points moved: a non-orthogonal mesh
    std::string fvSchemes;      // empty: the icoFoam cavity's
    std::string Usolver;
    int nNonOrth = 0;
    bool pisoFoam = false;      // constant/turbulenceProperties laminar: pisoFoam's explicit stress term
    int nProcs = 2;
    int pRefCell = 0;           // a cell of the whole mesh (399: the top right corner, not on processor0)
    std::string pSolver = "solver PCG; preconditioner DIC;";
};

std::string tightSolvers(const std::string& pSolver, const std::string& Usolver, int nNonOrth, int pRefCell)
{
    return header + "fvSolution; }\n"
        "solvers {\n"
        "  p { " + pSolver + " tolerance 1e-12; relTol 0; }\n"
        "  pFinal { $p; }\n"
        "  U { " + Usolver + " tolerance 1e-12; relTol 0; }\n"
        "}\n"
        "PISO { nCorrectors 2; nNonOrthogonalCorrectors " + std::to_string(nNonOrth) + "; pRefCell "
        + std::to_string(pRefCell) + "; pRefValue 0; }\n";
}

//- The cavity with tight tolerances, run to 0.25 s (50 steps), written at the end only.
void makeCase(const fs::path& dir, const Variant& v)
{
    fs::create_directories(dir / "constant");
    fs::copy(icoFoamCase / "0", dir / "0", fs::copy_options::recursive);
    fs::copy(icoFoamCase / "system", dir / "system", fs::copy_options::recursive);
    fs::copy(icoFoamCase / "constant", dir / "constant", fs::copy_options::recursive);
    PolyMesh mesh = PolyMesh::read(cavityMesh);
    if (v.distorted)
    {
        // A smooth displacement vanishing on the walls (0.1 m square): skewed, non-orthogonal cells
        const double L = 0.1, pi = std::numbers::pi;
        for (Vector& x : mesh.points)
        {
            const double dx = 0.0012 * std::sin(pi * x.x / L) * std::sin(2 * pi * x.y / L);
            const double dy = 0.0012 * std::sin(2 * pi * x.x / L) * std::sin(pi * x.y / L);
            x.x += dx;
            x.y += dy;
        }
    }
    mesh.write(dir / "constant/polyMesh", {StreamFormat{}, 17});
    test::writeText(dir / "system/controlDict", header + "controlDict; }\n"
        "application icoFoam; startFrom latestTime; startTime 0; stopAt endTime; endTime 0.25; deltaT 0.005;\n"
        "writeControl timeStep; writeInterval 50; purgeWrite 0; writeFormat binary; writePrecision 17;\n"
        "writeCompression off; timeFormat general; timePrecision 6; runTimeModifiable false;\n");
    test::writeText(dir / "system/fvSolution", tightSolvers(v.pSolver, v.Usolver, v.nNonOrth, v.pRefCell));
    if (!v.fvSchemes.empty()) test::writeText(dir / "system/fvSchemes", header + "fvSchemes; }\n" + v.fvSchemes);
    if (v.pisoFoam)
    {
        test::writeText(dir / "constant/turbulenceProperties", header + "turbulenceProperties; }\nsimulationType laminar;\n");
    }
    const std::string coeffs = v.method == "simple" ? "simpleCoeffs { n (2 1 1); delta 0.001; }\n"
                             : v.method == "hierarchical" ? "hierarchicalCoeffs { n (1 2 1); delta 0.001; order xyz; }\n"
                             : "";
    test::writeText(dir / "system/decomposeParDict", header + "decomposeParDict; }\n"
        "numberOfSubdomains " + std::to_string(v.nProcs) + ";\nmethod " + v.method + ";\n" + coeffs);
}

//- The small case the error tests break, one way each.
const Variant errorCase{"simple", "simple", false, "", "solver smoothSolver; smoother symGaussSeidel;", 0};

class ParallelRun : public ::testing::TestWithParam<Variant> {};

} // namespace

TEST_P(ParallelRun, parallelRunEqualsTheSerialRun)
{
    const Variant& v = GetParam();
    test::TempDir tmp;
    const fs::path serial = tmp / "serial", parallel = tmp / "parallel";
    makeCase(serial, v);
    makeCase(parallel, v);

    // hypre starts MPI in the serial run too: no LeakSanitizer there either (see mpirun())
    const std::string serialEnv = v.pSolver.find("BoomerAMG") != std::string::npos ? withoutLeakCheck + " " : "";
    runOk(serialEnv + bin("pisoFoamLike") + " -case " + serial.string());
    runOk(bin("decomposeCase") + " -case " + parallel.string());
    const test::CommandResult run = runOk(mpirun(v.nProcs) + bin("pisoFoamLike") + " -parallel -case " + parallel.string());
    ASSERT_FALSE(HasFailure());
    // The log is written once (process 0), with the global residuals
    EXPECT_NE(run.output.find("nProcs : " + std::to_string(v.nProcs) + "\n"), std::string::npos) << run.output;
    if (v.pisoFoam)
    {
        EXPECT_NE(run.output.find("Selecting laminar (Stokes) momentum transport"), std::string::npos) << run.output;
    }
    ASSERT_NE(run.output.find("Time = 0.25\n"), std::string::npos) << run.output;
    EXPECT_EQ(run.output.find("Time = 0.25\n"), run.output.rfind("Time = 0.25\n")) << run.output;
    for (int proc = 0; proc < v.nProcs; ++proc)
    {
        const fs::path dir = parallel / ("processor" + std::to_string(proc)) / "0.25";
        for (const char* f : {"U", "p", "phi"}) EXPECT_TRUE(fs::exists(dir / f)) << dir << " " << f;
    }
    runOk(bin("reconstructCase") + " -case " + parallel.string() + " -latestTime");
    ASSERT_FALSE(HasFailure());

    const std::size_t n = 400;
    const double dU = relativeL2(readInternal<Vector>(parallel / "0.25/U", n), readInternal<Vector>(serial / "0.25/U", n));
    const double dp = relativeL2(readInternal<double>(parallel / "0.25/p", n), readInternal<double>(serial / "0.25/p", n));
    std::cout << "[ measured ] " << v.name << ": relative L2 of U " << dU << ", of p " << dp << '\n';
    RecordProperty("relL2U", std::to_string(dU));
    RecordProperty("relL2p", std::to_string(dp));
    EXPECT_LT(dU, 1e-6);
    EXPECT_LT(dp, 1e-6);
    // Not the same run by accident: the flow has developed
    const auto U = readInternal<Vector>(serial / "0.25/U", n);
    double maxU = 0;
    for (const auto& u : U) maxU = std::max(maxU, mag(u));
    EXPECT_GT(maxU, 0.1);
}

INSTANTIATE_TEST_SUITE_P
(
    Cavity,
    ParallelRun,
    ::testing::Values
    (
        Variant{"simple", "simple", false, "", "solver smoothSolver; smoother symGaussSeidel;", 0},
        Variant{"scotch", "scotch", false, "", "solver smoothSolver; smoother symGaussSeidel;", 0},
        // Three subdomains of irregular shape, each with two neighbours; the pressure level
        // fixed in a cell that is not on processor0
        Variant{"scotch3", "scotch", false, "", "solver smoothSolver; smoother symGaussSeidel;", 0, false, 3, 399},
        Variant
        {
            "distortedLinearUpwind", "scotch", true,
            "ddtSchemes { default Euler; }\n"
            "gradSchemes { default Gauss linear; grad(p) leastSquares; grad(U) cellLimited Gauss linear 1; }\n"
            "divSchemes { default none; div(phi,U) Gauss linearUpwind grad(U); div((nuEff*dev2(T(grad(U))))) Gauss linear; }\n"
            "laplacianSchemes { default Gauss linear corrected; }\n"
            "interpolationSchemes { default linear; }\nsnGradSchemes { default corrected; }\n",
            "solver PBiCGStab; preconditioner DILU;", 1, true
        },
        Variant
        {
            "distortedLimitedLinearV", "hierarchical", true,
            "ddtSchemes { default Euler; }\n"
            "gradSchemes { default Gauss linear; grad(U) cellLimited leastSquares 1; }\n"
            "divSchemes { default none; div(phi,U) Gauss limitedLinearV 1; }\n"
            "laplacianSchemes { default Gauss linear limited 0.5; }\n"
            "interpolationSchemes { default linear; }\nsnGradSchemes { default limited 0.5; }\n",
            "solver smoothSolver; smoother DILUGaussSeidel;", 1
        },
        // BoomerAMG (hypre, across the processes) for p, and for U's asymmetric matrix
        Variant
        {
            "boomerAMGScotch2", "scotch", false, "", "solver PBiCGStab; preconditioner BoomerAMG;", 0, false, 2, 399,
            "solver PCG; preconditioner BoomerAMG;"
        }
    ),
    [](const ::testing::TestParamInfo<Variant>& param) { return param.param.name; }
);

TEST(ParallelRunErrors, withoutMpirunIsAnError)
{
    test::TempDir tmp;
    makeCase(tmp / "case", errorCase);
    const test::CommandResult r = test::run(bin("pisoFoamLike") + " -parallel -case " + (tmp / "case").string());
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("-parallel needs the processes started by mpirun"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(tmp / "case/0.25"));
}

TEST(ParallelRunErrors, noProcessorFoldersIsAnError)
{
    test::TempDir tmp;
    makeCase(tmp / "case", errorCase);
    const test::CommandResult r = runParallel(2, tmp / "case");
    EXPECT_NE(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("decompose the case first"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("processor0/constant/polyMesh"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(tmp / "case/0.25"));
}

TEST(ParallelRunErrors, moreProcessesThanSubdomainsIsAnError)
{
    test::TempDir tmp;
    makeCase(tmp / "case", errorCase);
    runOk(bin("decomposeCase") + " -case " + (tmp / "case").string());
    const test::CommandResult r = runParallel(3, tmp / "case");
    EXPECT_NE(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("processor2/constant/polyMesh"), std::string::npos) << r.output;
}

TEST(ParallelRunErrors, GAMGNamesTheSolversThatRunInParallel)
{
    test::TempDir tmp;
    const fs::path dir = tmp / "case";
    makeCase(dir, errorCase);
    std::string fvSolution = test::readText(dir / "system/fvSolution");
    const std::string pcg = "solver PCG; preconditioner DIC;";
    fvSolution.replace(fvSolution.find(pcg), pcg.size(), "solver GAMG; smoother GaussSeidel;");
    test::writeText(dir / "system/fvSolution", fvSolution);
    runOk(bin("decomposeCase") + " -case " + dir.string());
    const test::CommandResult r = runParallel(2, dir);
    EXPECT_NE(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("GAMG does not run in parallel yet"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("PCG"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("fvSolution"), std::string::npos) << r.output;
    // Serially the same case runs with GAMG
    runOk(bin("pisoFoamLike") + " -case " + dir.string());
}

TEST(ParallelRunErrors, aProcessorMeshRunSeriallyIsAnError)
{
    test::TempDir tmp;
    const fs::path dir = tmp / "case";
    makeCase(dir, errorCase);
    runOk(bin("decomposeCase") + " -case " + dir.string());
    fs::copy(dir / "system", dir / "processor0/system", fs::copy_options::recursive);
    fs::copy_file(dir / "constant/transportProperties", dir / "processor0/constant/transportProperties");
    const test::CommandResult r = test::run(bin("pisoFoamLike") + " -case " + (dir / "processor0").string());
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("processor patch procBoundary0to1"), std::string::npos) << r.output;
}

namespace
{

//- The numbers of a function object's table, row by row ('#' lines skipped).
std::vector<std::vector<double>> readTable(const fs::path& file)
{
    std::vector<std::vector<double>> rows;
    std::istringstream is(test::readText(file));
    for (std::string line; std::getline(is, line);)
    {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream ls(line);
        rows.emplace_back();
        for (double v; ls >> v;) rows.back().push_back(v);
    }
    return rows;
}

} // namespace

// forces, forceCoeffs, patchProbes and hydroLoads on the cavity's walls, run in 3 processes
// (each wall patch cut between them): process 0 writes one table each in the case's
// postProcessing/, every row the serial run's within the solvers' tolerance (1e-12): largest
// difference below 1e-6 of the column's largest value.
TEST(ParallelRun, functionObjectsWriteTheSerialRunsTables)
{
    test::TempDir tmp;
    const fs::path serial = tmp / "serial", parallel = tmp / "parallel";
    Variant v = errorCase;
    v.method = "scotch";
    v.nProcs = 3;
    for (const fs::path& dir : {serial, parallel})
    {
        makeCase(dir, v);
        std::string controlDict = test::readText(dir / "system/controlDict");
        test::writeText(dir / "system/controlDict", controlDict + "functions {\n"
            "  forces1 { type forces; patches (movingWall fixedWalls); rho rhoInf; rhoInf 1000; CofR (0.05 0.05 0.005); }\n"
            "  coeffs1 { type forceCoeffs; patches (movingWall); rho rhoInf; rhoInf 1000; CofR (0.05 0.05 0.005);\n"
            "            liftDir (0 1 0); dragDir (1 0 0); pitchAxis (0 0 1); magUInf 1; lRef 0.1; Aref 0.001; }\n"
            "  probes1 { type patchProbes; patch fixedWalls; fields (p); probeLocations ((0 0.05 0.005) (0.1 0.02 0.005) (0.07 0 0.005)); }\n"
            "  hydro1  { type hydroLoads; patches (movingWall fixedWalls); rho rhoInf; rhoInf 1000; }\n"
            "}\n");
    }
    runOk(bin("pisoFoamLike") + " -case " + serial.string());
    runOk(bin("decomposeCase") + " -case " + parallel.string());
    const test::CommandResult run = runOk(mpirun(v.nProcs) + bin("pisoFoamLike") + " -parallel -case " + parallel.string());
    ASSERT_FALSE(HasFailure()) << run.output;
    double worst = 0;
    std::string worstTable;
    for (const char* table : {"forces1/0/force.dat", "forces1/0/moment.dat", "coeffs1/0/coefficient.dat", "probes1/0/p",
                              "hydro1/0/movingWall.dat", "hydro1/0/fixedWalls.dat", "hydro1/0/body.dat"})
    {
        SCOPED_TRACE(table);
        const auto a = readTable(parallel / "postProcessing" / table);
        const auto b = readTable(serial / "postProcessing" / table);
        ASSERT_EQ(a.size(), 50u);
        ASSERT_EQ(a.size(), b.size());
        for (int proc = 0; proc < v.nProcs; ++proc)
        {
            EXPECT_FALSE(fs::exists(parallel / ("processor" + std::to_string(proc)) / "postProcessing"));
        }
        const double d = expectColumnsAgree(a, b, 1e-6, table);
        if (d > worst)
        {
            worst = d;
            worstTable = table;
        }
    }
    std::cout << "[ measured ] function object tables, parallel against serial: largest difference " << worst
              << " of the column's largest value (" << worstTable << ")\n";
    // Not zero by accident: the lid drags the water along it.
    EXPECT_GT(std::abs(readTable(serial / "postProcessing/forces1/0/force.dat").back()[1]), 1e-3);
}

// The Schäfer-Turek channel's cylinder (tutorials/validation/cylinder2D's geometry, a coarser
// scanToMesh 2D mesh of prisms, fluid at rest started by a uniform inflow of 0.3 m/s, Re 30)
// on 2 processes (scotch: the cut runs through the unstructured cells around the cylinder):
// U and p after 40 steps and every column of the cylinder's forceCoeffs table agree with the
// serial run to 1e-6.
TEST(ParallelRun, cylinderEqualsTheSerialRun)
{
    test::TempDir tmp;
    const fs::path mesh = tmp / "mesh", serial = tmp / "serial", parallel = tmp / "parallel";
    const fs::path tutorial = fs::path(AQUA_SOURCE_DIR) / "tutorials/validation/cylinder2D";
    fs::create_directories(mesh / "system");
    fs::copy(tutorial / "system/controlDict", mesh / "system/controlDict");
    test::writeText(mesh / "system/scanToMeshDict", header + "scanToMeshDict; }\n"
        "mode 2D;\n"
        "domain2D { cellSize 0.04; minAngle 25; zMin 0; zMax 0.01; emptyPatch frontAndBack;\n"
        "  outline { points ((0 0) (2.2 0) (2.2 0.41) (0 0.41)); patches (walls outlet walls inlet); size 0.04; }\n"
        "  holes { cylinder { shape circle; centre (0.2 0.2); radius 0.05; size 0.01; } }\n"
        "  patchTypes { inlet patch; outlet patch; walls wall; cylinder wall; } }\n");
    runOk(bin("scanToMesh") + " -case " + mesh.string());
    ASSERT_FALSE(HasFailure());
    const std::size_t n = std::size_t(PolyMesh::read(mesh / "constant/polyMesh").nCells());
    ASSERT_GT(n, 500u);
    for (const fs::path& dir : {serial, parallel})
    {
        fs::create_directories(dir / "constant");
        fs::create_directories(dir / "0");
        fs::copy(mesh / "constant/polyMesh", dir / "constant/polyMesh", fs::copy_options::recursive);
        fs::copy(tutorial / "system", dir / "system", fs::copy_options::recursive);
        fs::copy(tutorial / "constant", dir / "constant", fs::copy_options::recursive | fs::copy_options::skip_existing);
        for (const char* f : {"U", "p"}) fs::copy(tutorial / "0.orig" / f, dir / "0" / f);
        std::string U = test::readText(dir / "0/U");
        const std::string inlet = "value           uniform (0 0 0);";
        ASSERT_NE(U.find(inlet), std::string::npos);
        U.replace(U.find(inlet), inlet.size(), "value uniform (0.3 0 0);");
        test::writeText(dir / "0/U", U);
        test::writeText(dir / "system/controlDict", header + "controlDict; }\n"
            "application pisoFoam; startFrom startTime; startTime 0; stopAt endTime; endTime 0.2; deltaT 0.005;\n"
            "writeControl timeStep; writeInterval 40; purgeWrite 0; writeFormat binary; writePrecision 17;\n"
            "writeCompression off; timeFormat general; timePrecision 6; runTimeModifiable false;\n"
            "functions { coeffs { type forceCoeffs; patches (cylinder); rho rhoInf; rhoInf 1; CofR (0.2 0.2 0.005);\n"
            "  liftDir (0 1 0); dragDir (1 0 0); pitchAxis (0 0 1); magUInf 0.3; lRef 0.1; Aref 0.001; } }\n");
        test::writeText(dir / "system/fvSolution", tightSolvers("solver PCG; preconditioner DIC;",
                                                                "solver smoothSolver; smoother symGaussSeidel;", 1, 0));
        test::writeText(dir / "system/decomposeParDict", header + "decomposeParDict; }\nnumberOfSubdomains 2;\nmethod scotch;\n");
    }
    runOk(bin("pisoFoamLike") + " -case " + serial.string());
    runOk(bin("decomposeCase") + " -case " + parallel.string());
    runOk(mpirun(2) + bin("pisoFoamLike") + " -parallel -case " + parallel.string());
    runOk(bin("reconstructCase") + " -latestTime -case " + parallel.string());
    ASSERT_FALSE(HasFailure());

    const double dU = relativeL2(readInternal<Vector>(parallel / "0.2/U", n), readInternal<Vector>(serial / "0.2/U", n));
    const double dp = relativeL2(readInternal<double>(parallel / "0.2/p", n), readInternal<double>(serial / "0.2/p", n));
    const auto a = readTable(parallel / "postProcessing/coeffs/0/coefficient.dat");
    const auto b = readTable(serial / "postProcessing/coeffs/0/coefficient.dat");
    ASSERT_EQ(b.size(), 40u);
    const double worst = expectColumnsAgree(a, b, 1e-6, "coefficient.dat", 1);
    std::cout << "[ measured ] cylinder, " << n << " cells, 2 processes: relative L2 of U " << dU << ", of p " << dp
              << "; force coefficients within " << worst << " of each column's largest value\n";
    EXPECT_LT(dU, 1e-6);
    EXPECT_LT(dp, 1e-6);
    EXPECT_GT(b.back()[2], 0.1);     // Cd (time Cm Cd Cl ...): the flow pushes on the cylinder
}
