// Mapping fields between meshes of the same domain (libraries/finiteVolume/mapFields.hpp,
// fluxProjection.hpp, mapCaseFields.hpp; the cell search: tests/mesh/cellLocator.cpp): a linear field is reproduced to round-off
// by the second order between different tetrahedral and hexahedral meshes, also outside the
// source mesh; a smooth field's error falls as h^2 (h with the first order); the projected flux
// of a mapped velocity is divergence-free to the solver's tolerance; the case-level mapping
// keeps the target's boundary conditions and refuses bad input.
#include "caseWriter.hpp"
#include "cellLocator.hpp"
#include "dictionaryIO.hpp"
#include "fluxProjection.hpp"
#include "mapCaseFields.hpp"
#include "meshMotion.hpp"
#include "pointsFile.hpp"
#include "tetMesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using namespace aqua;
using test::TempDir;

namespace
{

BoxMeshSpec box(Vector lo, Vector hi, label nx, label ny, label nz, const std::string& walls = "walls")
{
    BoxMeshSpec s;
    s.min = lo;
    s.max = hi;
    s.nCells = {nx, ny, nz};
    for (auto& side : s.sides) side = {walls, "wall"};
    return s;
}

PolyMesh tetBox(const BoxMeshSpec& s) { return splitHexesIntoTets(makeBoxMesh(s), s); }

double linearScalar(const Vector& x) { return 1.5 + 2 * x.x - 3 * x.y + 0.5 * x.z; }
Vector linearVector(const Vector& x) { return {0.1 + x.y, -x.x + 2 * x.z, 3 * x.x - x.y + 0.2}; }
double smoothScalar(const Vector& x) { return std::sin(3 * x.x) * std::cos(2 * x.y) + x.z * x.z; }

//- A field of `mesh` with calculated boundaries holding f at the cell and face centres.
template<class Type, class F>
VolField<Type> exactField(const std::string& name, const FvMesh& mesh, F f)
{
    VolField<Type> v(name, mesh, DimensionSet{});
    for (label c = 0; c < mesh.nCells(); ++c) v.internal()[std::size_t(c)] = f(mesh.C()[std::size_t(c)]);
    for (label b = 0; b < mesh.nBoundaryFaces(); ++b)
    {
        v.boundary()[std::size_t(b)] = f(mesh.Cf()[std::size_t(mesh.nInternalFaces() + b)]);
    }
    return v;
}

struct Located
{
    std::unique_ptr<MeshGeometry> geometry;
    std::unique_ptr<CellLocator> locator;
};
Located locator(const FvMesh& m)
{
    Located l;
    l.geometry = std::make_unique<MeshGeometry>(MeshGeometry{m.Cf(), m.Sf(), m.C(), m.V()});
    l.locator = std::make_unique<CellLocator>(m.polyMesh(), *l.geometry);
    return l;
}

template<class Type, class F>
double maxMapError(const FvMesh& source, const FvMesh& target, F f, MapOrder order)
{
    const auto l = locator(source);
    const CellAddressing addr = locateCells(*l.locator, source.C(), target.C());
    const auto mapped = mapCellValues(exactField<Type>("psi", source, f), addr, target.C(), order);
    double err = 0;
    for (std::size_t c = 0; c < mapped.size(); ++c) err = std::max(err, magnitude(mapped[c] - f(target.C()[c])));
    return err;
}

} // namespace

TEST(MapFields, linearFieldsExactBetweenDifferentTetMeshes)
{
    FvMesh source(tetBox(box({0, 0, 0}, {1, 0.8, 0.6}, 5, 4, 3)));
    FvMesh target(tetBox(box({0, 0, 0}, {1, 0.8, 0.6}, 7, 6, 4)));
    EXPECT_LT(maxMapError<double>(source, target, linearScalar, MapOrder::second), 1e-12);
    EXPECT_LT(maxMapError<Vector>(source, target, linearVector, MapOrder::second), 1e-12);
    // the first order is the source cell's value: an O(h) error
    EXPECT_GT(maxMapError<double>(source, target, linearScalar, MapOrder::first), 0.05);
}

TEST(MapFields, linearFieldsExactFromHexesToTetsAndOutsideTheSource)
{
    // the target reaches beyond the source on every side: those centres take the nearest cell
    FvMesh source(makeBoxMesh(box({0, 0, 0}, {1, 0.8, 0.6}, 6, 5, 4)));
    FvMesh target(tetBox(box({-0.05, -0.05, -0.05}, {1.05, 0.85, 0.65}, 5, 4, 4)));
    const auto l = locator(source);
    const CellAddressing addr = locateCells(*l.locator, source.C(), target.C());
    EXPECT_GT(addr.nOutside, 0);
    EXPECT_LT(addr.nOutside, target.nCells());
    EXPECT_LT(maxMapError<double>(source, target, linearScalar, MapOrder::second), 1e-12);
    EXPECT_LT(maxMapError<Vector>(source, target, linearVector, MapOrder::second), 1e-12);
}

TEST(MapFields, smoothFieldErrorFallsAsHSquaredAndHFirstOrder)
{
    FvMesh target(tetBox(box({0, 0, 0}, {1, 1, 1}, 9, 9, 9)));
    std::vector<double> second, first;
    for (label n : {6, 12, 24})
    {
        FvMesh source(tetBox(box({0, 0, 0}, {1, 1, 1}, n, n, n)));
        second.push_back(maxMapError<double>(source, target, smoothScalar, MapOrder::second));
        first.push_back(maxMapError<double>(source, target, smoothScalar, MapOrder::first));
    }
    for (std::size_t i = 1; i < second.size(); ++i)
    {
        const double order2 = std::log2(second[i - 1] / second[i]);
        const double order1 = std::log2(first[i - 1] / first[i]);
        EXPECT_GT(order2, 1.7) << "second order, refinement " << i << ": " << second[i - 1] << " -> " << second[i];
        EXPECT_GT(order1, 0.8) << "first order, refinement " << i << ": " << first[i - 1] << " -> " << first[i];
        EXPECT_LT(order1, 1.3);
        std::cout << "[mapFields] smooth field, max error second order " << second[i - 1] << " -> " << second[i]
                  << " (order " << order2 << "), first order " << first[i - 1] << " -> " << first[i]
                  << " (order " << order1 << ")\n";
    }
}

namespace
{

const char* wallU = "walls { type fixedValue; value uniform (0 0 0); }";
const char* wallP = "walls { type zeroGradient; }";
const char* pcorrSolver = "solvers { pcorr { solver PCG; preconditioner DIC; tolerance 1e-12; relTol 0; maxIter 1000; } }";

} // namespace

TEST(ProjectFlux, mappedVelocityBecomesDivergenceFree)
{
    FvMesh m(tetBox(box({0, 0, 0}, {1, 0.8, 0.6}, 6, 5, 4)));
    m.setSchemes(FvSchemes(parseDictionary("gradSchemes { default Gauss linear; } laplacianSchemes { default Gauss linear corrected; } "
                                           "interpolationSchemes { default linear; } snGradSchemes { default corrected; }", "test")));
    TempDir tmp;
    test::writeVolField(tmp / "0/U", "volVectorField", "[0 1 -1 0 0 0 0]", "uniform (0 0 0)", wallU);
    test::writeVolField(tmp / "0/p", "volScalarField", "[0 2 -2 0 0 0 0]", "uniform 0", wallP);
    VolVectorField U = VolVectorField::read("U", m, tmp / "0");
    const VolScalarField p = VolScalarField::read("p", m, tmp / "0");
    for (std::size_t c = 0; c < U.internal().size(); ++c) U.internal()[c] = linearVector(m.C()[c]) + Vector{m.C()[c].x, 0, 0};
    U.correctBoundaryConditions();
    const Dictionary solvers = parseDictionary(pcorrSolver, "test");
    test::NullStream log;
    for (int nonOrth : {0, 2})
    {
        const FluxProjection r = projectFlux(U, p, solvers.subDict("solvers").subDict("pcorr"), nonOrth, log);
        EXPECT_GT(r.continuityErrorBefore, 0.1);
        EXPECT_LT(r.continuityErrorAfter, 1e-10 * r.continuityErrorBefore) << nonOrth << " non-orthogonal correctors";
        const std::vector<double> div = fvc::div(r.phi, m);
        for (std::size_t c = 0; c < div.size(); ++c) ASSERT_LT(std::abs(div[c]), 1e-9) << "cell " << c;
    }
}

TEST(ProjectFlux, unbalancedBoundaryFluxWithoutFixedPressureIsAnError)
{
    FvMesh m(tetBox(box({0, 0, 0}, {1, 1, 1}, 3, 3, 3)));
    m.setSchemes(FvSchemes(parseDictionary("gradSchemes { default Gauss linear; } laplacianSchemes { default Gauss linear corrected; } "
                                           "interpolationSchemes { default linear; }", "test")));
    TempDir tmp;
    test::writeVolField(tmp / "0/U", "volVectorField", "[0 1 -1 0 0 0 0]", "uniform (0 0 0)",
                        "walls { type fixedValue; value uniform (1 0 0); }");
    test::writeVolField(tmp / "0/p", "volScalarField", "[0 2 -2 0 0 0 0]", "uniform 0", wallP);
    VolVectorField U = VolVectorField::read("U", m, tmp / "0");
    // a source: the walls blow outwards everywhere
    const auto& Cf = m.Cf();
    for (std::size_t b = 0; b < U.boundary().size(); ++b) U.boundary()[b] = Cf[std::size_t(m.nInternalFaces()) + b] - Vector{0.5, 0.5, 0.5};
    const VolScalarField p = VolScalarField::read("p", m, tmp / "0");
    const Dictionary solvers = parseDictionary(pcorrSolver, "test");
    test::NullStream log;
    try
    {
        projectFlux(U, p, solvers.subDict("solvers").subDict("pcorr"), 0, log);
        FAIL() << "no error";
    }
    catch (const FatalError& e)
    {
        EXPECT_NE(std::string(e.what()).find("do not balance"), std::string::npos) << e.what();
    }
}

// * * * * * * * * * * * * * * * * the case-level mapping * * * * * * * * * * * * * * * * //

namespace
{

//- A case of a tetrahedral box: mesh, system/, 0/U and 0/p (walls: U fixed at zero, p zero
//  gradient), and the linear fields written at `time` if given.
void writeBoxCase(const std::filesystem::path& dir, const BoxMeshSpec& spec, const std::string& time = {},
                  bool tets = true)
{
    const PolyMesh mesh = tets ? tetBox(spec) : makeBoxMesh(spec);
    test::writeMesh(dir, mesh);
    test::IcoFoamSettings s;
    s.laplacianScheme = "Gauss linear corrected";
    s.snGradScheme = "corrected";
    test::writeIcoFoamDicts(dir, s);
    const std::string wall = spec.sides[0].name;
    test::writeVolField(dir / "0/U", "volVectorField", "[0 1 -1 0 0 0 0]", "uniform (0 0 0)",
                        wall + " { type fixedValue; value uniform (0 0 0); }");
    test::writeVolField(dir / "0/p", "volScalarField", "[0 2 -2 0 0 0 0]", "uniform 0", wall + " { type zeroGradient; }");
    if (time.empty()) return;
    const FvMesh m{PolyMesh(mesh)};
    std::vector<Vector> U, Ub;
    std::vector<double> p, pb;
    for (const auto& c : m.C()) { U.push_back(linearVector(c)); p.push_back(linearScalar(c)); }
    for (label f = m.nInternalFaces(); f < m.nFaces(); ++f)
    {
        Ub.push_back(linearVector(m.Cf()[std::size_t(f)]));
        pb.push_back(linearScalar(m.Cf()[std::size_t(f)]));
    }
    test::writeVolField(dir / time / "U", "volVectorField", "[0 1 -1 0 0 0 0]", test::nonuniformList(U),
                        wall + " { type calculated; value " + test::nonuniformList(Ub) + "; }");
    test::writeVolField(dir / time / "p", "volScalarField", "[0 2 -2 0 0 0 0]", test::nonuniformList(p),
                        wall + " { type calculated; value " + test::nonuniformList(pb) + "; }");
    test::writeVolField(dir / time / "T", "volScalarField", "[0 0 0 1 0 0 0]", "uniform 300",
                        wall + " { type zeroGradient; }");
}

MapCaseFieldsOptions options(const TempDir& tmp)
{
    MapCaseFieldsOptions o;
    o.sourceCase = tmp / "source";
    o.targetCase = tmp / "target";
    return o;
}

template<class E, class F>
std::string errorOf(F f)
{
    try
    {
        f();
    }
    catch (const E& e)
    {
        return e.what();
    }
    return "no error";
}

} // namespace

TEST(MapCaseFields, mapsKeepsTargetBoundaryConditionsAndProjectsPhi)
{
    TempDir tmp;
    writeBoxCase(tmp / "source", box({0, 0, 0}, {1, 0.8, 0.6}, 5, 4, 3), "0.5");
    writeBoxCase(tmp / "target", box({0, 0, 0}, {1, 0.8, 0.6}, 6, 5, 4));
    std::ostringstream log;
    const MapCaseFieldsResult r = mapCaseFields(options(tmp), log);
    EXPECT_EQ(r.outputDir, tmp / "target/0.5");
    // T has no boundary conditions in the target's 0/: not mapped, as mapFields does
    EXPECT_EQ(r.mapped, (std::vector<std::string>{"U", "p", "phi"})) << log.str();
    EXPECT_NE(log.str().find("T: not in"), std::string::npos) << log.str();
    EXPECT_EQ(r.addressing.nOutside, 0);

    FvMesh target(FvMesh::read(tmp / "target"));
    const VolScalarField p = VolScalarField::read("p", target, tmp / "target/0.5");
    const VolVectorField U = VolVectorField::read("U", target, tmp / "target/0.5");
    for (std::size_t c = 0; c < p.internal().size(); ++c)
    {
        ASSERT_NEAR(p.internal()[c], linearScalar(target.C()[c]), 1e-12);
        ASSERT_LT(mag(U.internal()[c] - linearVector(target.C()[c])), 1e-12);
    }
    EXPECT_EQ(U.patchField(0).type(), "fixedValue");                  // the target's, not the source's calculated
    for (const Vector& ub : U.boundary()) EXPECT_EQ(mag(ub), 0.0);
    EXPECT_EQ(p.patchField(0).type(), "zeroGradient");
    const SurfaceScalarField phi = SurfaceScalarField::read("phi", target, tmp / "target/0.5");
    const std::vector<double> div = fvc::div(phi.values, target);
    double maxDiv = 0;
    for (double d : div) maxDiv = std::max(maxDiv, std::abs(d));
    EXPECT_LT(maxDiv, 1e-8);
    EXPECT_LT(r.flux.continuityErrorAfter, 1e-10 * r.flux.continuityErrorBefore);
}

TEST(MapCaseFields, movingSourcePointsAreUsed)
{
    // the source's points moved by +0.1 in x at 0.5; the linear field follows the moved cells
    TempDir tmp;
    const BoxMeshSpec s = box({-0.1, 0, 0}, {0.9, 0.8, 0.6}, 5, 4, 3);
    writeBoxCase(tmp / "source", s, "0.5");
    PolyMesh moved = tetBox(s);
    for (auto& x : moved.points) x.x += 0.1;
    {
        const FvMesh m{PolyMesh(moved)};
        std::vector<double> p, pb;
        for (const auto& c : m.C()) p.push_back(linearScalar(c));
        for (label f = m.nInternalFaces(); f < m.nFaces(); ++f) pb.push_back(linearScalar(m.Cf()[std::size_t(f)]));
        test::writeVolField(tmp / "source/0.5/p", "volScalarField", "[0 2 -2 0 0 0 0]", test::nonuniformList(p),
                            "walls { type calculated; value " + test::nonuniformList(pb) + "; }");
        writeMovedPoints(tmp / "source/0.5", moved.points, WriteOptions{{}, 17});
    }
    writeBoxCase(tmp / "target", box({0, 0, 0}, {1, 0.8, 0.6}, 6, 5, 4));
    MapCaseFieldsOptions o = options(tmp);
    o.fields = {"p"};
    std::ostringstream log;
    const MapCaseFieldsResult r = mapCaseFields(o, log);
    EXPECT_EQ(r.addressing.nOutside, 0) << log.str();
    EXPECT_FALSE(r.fluxProjected);
    FvMesh target(FvMesh::read(tmp / "target"));
    const VolScalarField p = VolScalarField::read("p", target, tmp / "target/0.5");
    for (std::size_t c = 0; c < p.internal().size(); ++c) ASSERT_NEAR(p.internal()[c], linearScalar(target.C()[c]), 1e-12);
}

TEST(MapCaseFields, movingTargetGetsItsMotionsPointsAtTheOutputTime)
{
    // The target box (x in [-0.2, 0.8]) moves at (0.4 0 0) m/s (solidBody linearMotion): at
    // 0.5 s it covers the source's x in [0, 1]; the fields are mapped onto the moved cells and
    // the moved points written with them, for the solver that continues from there.
    TempDir tmp;
    writeBoxCase(tmp / "source", box({0, 0, 0}, {1, 0.8, 0.6}, 5, 4, 3), "0.5");
    const BoxMeshSpec spec = box({-0.2, 0, 0}, {0.8, 0.8, 0.6}, 6, 5, 4);
    writeBoxCase(tmp / "target", spec);
    test::writeText(tmp / "target/constant/dynamicMeshDict",
                    "FoamFile { version 2.0; format ascii; class dictionary; object dynamicMeshDict; }\n"
                    "dynamicFvMesh dynamicMotionSolverFvMesh;\nmotionSolver solidBody;\n"
                    "solidBodyMotionFunction linearMotion;\nlinearMotionCoeffs { velocity (0.4 0 0); }\n");
    std::ostringstream log;
    const MapCaseFieldsResult r = mapCaseFields(options(tmp), log);
    EXPECT_TRUE(r.pointsPlaced);
    EXPECT_NE(log.str().find("points placed at t = 0.5 s"), std::string::npos) << log.str();
    EXPECT_EQ(r.addressing.nOutside, 0) << log.str();
    const std::vector<Vector> points = readPolyMeshPoints(tmp / "target/0.5/polyMesh/points");
    const PolyMesh rest = tetBox(spec);
    ASSERT_EQ(points.size(), rest.points.size());
    for (std::size_t i = 0; i < points.size(); ++i) ASSERT_LT(mag(points[i] - rest.points[i] - Vector{0.2, 0, 0}), 1e-12);
    PolyMesh moved = rest;
    moved.points = points;
    const FvMesh target{std::move(moved)};
    const VolScalarField p = VolScalarField::read("p", target, tmp / "target/0.5");
    for (std::size_t c = 0; c < p.internal().size(); ++c) ASSERT_NEAR(p.internal()[c], linearScalar(target.C()[c]), 1e-12);

    // Points already at the output time are used as they are, not placed again.
    MapCaseFieldsOptions o = options(tmp);
    o.overwrite = true;
    const MapCaseFieldsResult again = mapCaseFields(o, log);
    EXPECT_FALSE(again.pointsPlaced);
}

TEST(MapCaseFields, badInputIsAClearError)
{
    TempDir tmp;
    writeBoxCase(tmp / "source", box({0, 0, 0}, {1, 0.8, 0.6}, 3, 3, 3), "0.5");
    writeBoxCase(tmp / "target", box({0, 0, 0}, {1, 0.8, 0.6}, 4, 3, 3));
    std::ostringstream log;

    MapCaseFieldsOptions o = options(tmp);
    o.sourceTime = "0.7";
    std::string e = errorOf<FatalIOError>([&] { mapCaseFields(o, log); });
    EXPECT_NE(e.find("Time 0.7 not found"), std::string::npos) << e;
    EXPECT_NE(e.find("0.5"), std::string::npos) << e;      // the valid choices

    o = options(tmp);
    o.fields = {"k"};
    e = errorOf<FatalIOError>([&] { mapCaseFields(o, log); });
    EXPECT_NE(e.find("Field k is not a volScalarField"), std::string::npos) << e;

    o.fields = {"T"};
    e = errorOf<FatalIOError>([&] { mapCaseFields(o, log); });
    EXPECT_NE(e.find("no boundary conditions in the target"), std::string::npos) << e;

    // writing over the target's own inputs (its 0/) needs -overwrite
    o = options(tmp);
    o.outputTime = "0";
    e = errorOf<FatalIOError>([&] { mapCaseFields(o, log); });
    EXPECT_NE(e.find("holds the target's boundary conditions"), std::string::npos) << e;

    // a second run would replace the first's output
    o = options(tmp);
    mapCaseFields(o, log);
    const std::string before = test::readText(tmp / "target/0.5/U");
    e = errorOf<FatalIOError>([&] { mapCaseFields(o, log); });
    EXPECT_NE(e.find("pass -overwrite"), std::string::npos) << e;
    EXPECT_EQ(test::readText(tmp / "target/0.5/U"), before);
    o.overwrite = true;
    EXPECT_NO_THROW(mapCaseFields(o, log));

    // other patches: not the same domain
    writeBoxCase(tmp / "other", box({0, 0, 0}, {1, 0.8, 0.6}, 4, 3, 3, "sides"));
    o = options(tmp);
    o.targetCase = tmp / "other";
    e = errorOf<FatalError>([&] { mapCaseFields(o, log); });
    EXPECT_NE(e.find("The patches do not match"), std::string::npos) << e;
    EXPECT_NE(e.find("(sides)"), std::string::npos) << e;

    // a target field without an entry for one of its patches
    test::writeVolField(tmp / "target/0/p", "volScalarField", "[0 2 -2 0 0 0 0]", "uniform 0", "other { type zeroGradient; }");
    o = options(tmp);
    o.outputTime = "0.6";
    e = errorOf<FatalIOError>([&] { mapCaseFields(o, log); });
    EXPECT_NE(e.find("No boundary condition for patch walls"), std::string::npos) << e;
    EXPECT_FALSE(std::filesystem::exists(tmp / "target/0.6"));
}

TEST(MapCaseFields, applicationHelpAndExitStatus)
{
    const std::string app = std::string(AQUA_BIN_DIR) + "/mapCaseFields";
    const auto help = test::run(app + " -help");
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_NE(help.output.find("-sourceTime"), std::string::npos) << help.output;
    TempDir tmp;
    writeBoxCase(tmp / "target", box({0, 0, 0}, {1, 0.8, 0.6}, 3, 3, 3));
    const auto bad = test::run(app + " " + (tmp / "nowhere").string() + " -case " + (tmp / "target").string() + " 2>&1");
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_NE(bad.output.find("No mesh"), std::string::npos) << bad.output;
}
