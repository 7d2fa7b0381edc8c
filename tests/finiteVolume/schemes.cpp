// Every scheme of fvSchemes that pisoFoamLike supports, run on OpenFOAM's cavity: each must
// parse, run, and stay close to the Gauss linear solution; unsupported names must be refused
// listing the supported ones. Plus fvc::reconstruct of a uniform flux.
#include "fieldFile.hpp"
#include "pisoSolver.hpp"
#include "testHelpers.hpp"

#include <cmath>
#include <sstream>

using namespace aqua;
using aqua::test::TempDir;
namespace fs = std::filesystem;

namespace
{

const fs::path reference = fs::path(AQUA_TEST_DATA) / "finiteVolume/openfoamReference/cavity/icoFoam";
const fs::path cavityMesh = fs::path(AQUA_TEST_DATA) / "mesh/openfoamReference/cavity/polyMesh";

//- The icoFoam cavity with fvSchemes replaced by `schemes`, run to 0.1 s; U at 0.1.
std::vector<Vector> runCavity(const std::string& schemes)
{
    TempDir tmp;
    for (const char* d : {"0", "constant", "system"}) fs::copy(reference / d, tmp / d, fs::copy_options::recursive);
    fs::copy(cavityMesh, tmp / "constant/polyMesh", fs::copy_options::recursive);
    aqua::test::writeText(tmp / "system/fvSchemes",
        "FoamFile { version 2.0; format ascii; class dictionary; object fvSchemes; }\n" + schemes);
    std::string cd = aqua::test::readText(tmp / "system/controlDict");
    cd.replace(cd.find("endTime         0.5;"), 20, "endTime         0.1;");
    aqua::test::writeText(tmp / "system/controlDict", cd);
    std::ostringstream log;
    Time runTime(tmp.path(), log);
    PisoSolver(runTime, log).run();
    return FieldFile::read(tmp / "0.1/U").internalField<Vector>(400);
}

std::string schemesWith(const std::string& ddt, const std::string& grad, const std::string& div,
                        const std::string& laplacian, const std::string& snGrad)
{
    return "ddtSchemes { default " + ddt + "; }\n"
           "gradSchemes { default Gauss linear; grad(U) " + grad + "; }\n"
           "divSchemes { default none; div(phi,U) " + div + "; }\n"
           "laplacianSchemes { default " + laplacian + "; }\n"
           "interpolationSchemes { default linear; }\n"
           "snGradSchemes { default " + snGrad + "; }\n";
}

double relativeDifference(const std::vector<Vector>& a, const std::vector<Vector>& b)
{
    double num = 0, den = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        num += magSqr(a[i] - b[i]);
        den += magSqr(b[i]);
    }
    return std::sqrt(num / den);
}

} // namespace

TEST(schemes, everySupportedSchemeRunsAndStaysCloseToGaussLinear)
{
    const auto base = runCavity(schemesWith("Euler", "Gauss linear", "Gauss linear", "Gauss linear orthogonal", "orthogonal"));
    struct Case { const char* ddt; const char* grad; const char* div; const char* lap; const char* sn; double tol; };
    // Tolerances: the cavity at Re 10 is diffusion dominated, so convection schemes change U
    // little; first-order upwind and the limiters most, second-order schemes least.
    const Case cases[] =
    {
        {"backward", "Gauss linear", "Gauss linear", "Gauss linear orthogonal", "orthogonal", 0.02},
        {"Euler", "leastSquares", "Gauss linearUpwind grad(U)", "Gauss linear corrected", "corrected", 0.02},
        {"Euler", "cellLimited Gauss linear 1", "Gauss linearUpwind grad(U)", "Gauss linear corrected", "corrected", 0.02},
        {"Euler", "cellLimited leastSquares 0.5", "Gauss LUST grad(U)", "Gauss linear uncorrected", "uncorrected", 0.02},
        {"Euler", "Gauss linear", "Gauss limitedLinearV 1", "Gauss linear limited corrected 0.33", "limited corrected 0.33", 0.05},
        {"Euler", "Gauss linear", "Gauss limitedLinear 1", "Gauss linear limited 0.5", "limited 0.5", 0.05},
        {"Euler", "Gauss linear", "Gauss upwind", "Gauss linear corrected", "corrected", 0.1},
    };
    for (const auto& c : cases)
    {
        const auto U = runCavity(schemesWith(c.ddt, c.grad, c.div, c.lap, c.sn));
        const double d = relativeDifference(U, base);
        EXPECT_LT(d, c.tol) << c.ddt << " / " << c.grad << " / " << c.div << " / " << c.lap;
        // on this orthogonal mesh the non-orthogonal corrections vanish: corrected = orthogonal
        std::cout << c.ddt << " | " << c.grad << " | " << c.div << " | " << c.lap << ": relative difference " << d << '\n';
    }
}

TEST(schemes, unsupportedNamesAreRefusedListingTheSupportedOnes)
{
    const char* bad[] =
    {
        "ddtSchemes { default CrankNicolson 0.9; }",
        "divSchemes { default none; div(phi,U) Gauss QUICK; }",
        "gradSchemes { default fourth; }",
        "laplacianSchemes { default Gauss harmonic corrected; }",
    };
    const std::string good = schemesWith("Euler", "Gauss linear", "Gauss linear", "Gauss linear orthogonal", "orthogonal");
    for (const char* b : bad)
    {
        const std::string section = std::string(b).substr(0, std::string(b).find(' '));
        // replace the section in the good schemes by the bad one
        std::string s = good;
        const auto start = s.find(section);
        const auto end = s.find('\n', start);
        s.replace(start, end - start, b);
        try
        {
            runCavity(s);
            ADD_FAILURE() << "accepted: " << b;
        }
        catch (const FatalIOError& e)
        {
            EXPECT_FALSE(e.validChoices().empty()) << e.what();
            EXPECT_GT(e.where().firstLine, 0) << e.what();
        }
    }
}

TEST(schemes, reconstructOfAUniformFluxIsTheUniformVelocity)
{
    const FvMesh mesh(PolyMesh::read(cavityMesh));
    const Vector U0{0.3, -0.7, 0};
    std::vector<double> phi(std::size_t(mesh.nFaces()));
    for (std::size_t f = 0; f < phi.size(); ++f) phi[f] = dot(mesh.Sf()[f], U0);
    for (const auto& v : fvc::reconstruct(phi, mesh))
    {
        EXPECT_NEAR(v.x, U0.x, 1e-12);
        EXPECT_NEAR(v.y, U0.y, 1e-12);
        EXPECT_EQ(v.z, 0.0);    // the empty direction
    }
}
