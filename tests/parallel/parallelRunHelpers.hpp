// Helpers of the tests that run `mpirun -np N pisoFoamLike -parallel` against the serial run
// (parallelRun.cpp, parallelMovingMesh.cpp): the applications of the build, mpirun, and the
// cell-by-cell comparison of reconstructed fields.
#pragma once

#include "fieldFile.hpp"
#include "testHelpers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace aqua::test
{

//- The icoFoam cavity (20 x 20 cells) both test files start from.
inline const std::filesystem::path icoFoamCase = std::filesystem::path(AQUA_TEST_DATA) / "finiteVolume/openfoamReference/cavity/icoFoam";
inline const std::filesystem::path cavityMesh = std::filesystem::path(AQUA_TEST_DATA) / "mesh/openfoamReference/cavity/polyMesh";

inline std::string bin(const std::string& name)
{
    return std::string(AQUA_BIN_DIR) + "/" + name;
}

//- The sanitizer options of a process that starts MPI: without LeakSanitizer. OpenMPI's
//  components (dlopen'd plugins) keep allocations from MPI_Init to exit and are unloaded by
//  MPI_Finalize, so their leaks cannot even be attributed to a library to suppress (measured:
//  about 116 kB in 3,340 allocations per process, "<unknown module>"). The serial runs of the
//  same tests leak-check the solver; the processor-patch code is not leak-checked.
//  AddressSanitizer's other checks and UBSan stay on. (The variable is ignored by other builds.)
//  hypre (BoomerAMG) starts MPI in a serial run too: prefix such a command with
//  `withoutLeakCheck + ' '`.
inline const std::string withoutLeakCheck = "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1";

//- mpirun with np processes (withoutLeakCheck).
inline std::string mpirun(int np)
{
    return std::string(AQUA_MPIEXEC) + " -x " + withoutLeakCheck + " -np " + std::to_string(np) + " --oversubscribe ";
}

inline const std::string header = "FoamFile { version 2.0; format ascii; class dictionary; object ";

//- The internal field of a field file, `n` cells.
template<class Type>
std::vector<Type> readInternal(const std::filesystem::path& file, std::size_t n)
{
    return FieldFile::read(file).internalField<Type>(n);
}

inline double mag2(double v) { return v * v; }
inline double mag2(const Vector& v) { return magSqr(v); }

//- |a - ref| / |ref| over all elements (L2).
template<class Type>
double relativeL2(const std::vector<Type>& a, const std::vector<Type>& ref)
{
    double d = 0, r = 0;
    for (std::size_t i = 0; i < ref.size(); ++i)
    {
        d += mag2(a[i] - ref[i]);
        r += mag2(ref[i]);
    }
    return std::sqrt(d / r);
}

//- Expect every column of table `a` from `firstColumn` on to be `reference`'s within
//  `tolerance` of the column's largest |value| (plus 1e-12), row for row; `what` names the
//  table in a failure. Returns the largest difference relative to its column's largest value.
inline double expectColumnsAgree(const std::vector<std::vector<double>>& a, const std::vector<std::vector<double>>& reference,
                                 double tolerance, const std::string& what, std::size_t firstColumn = 0)
{
    EXPECT_EQ(a.size(), reference.size()) << what << ": rows";
    if (a.size() != reference.size() || reference.empty()) return 1;
    double worst = 0;
    for (std::size_t c = firstColumn; c < reference[0].size(); ++c)
    {
        double scale = 0, difference = 0;
        for (std::size_t r = 0; r < reference.size(); ++r)
        {
            if (a[r].size() != reference[r].size())
            {
                ADD_FAILURE() << what << ": row " << r << " has " << a[r].size() << " columns, not " << reference[r].size();
                return 1;
            }
            scale = std::max(scale, std::abs(reference[r][c]));
            difference = std::max(difference, std::abs(a[r][c] - reference[r][c]));
        }
        EXPECT_LE(difference, tolerance * scale + 1e-12) << what << " column " << c;
        if (scale > 0) worst = std::max(worst, difference / scale);
    }
    return worst;
}

//- Run `command`, expecting exit status 0.
inline CommandResult runOk(const std::string& command)
{
    const CommandResult r = run(command);
    EXPECT_EQ(r.exitCode, 0) << command << "\n" << r.output;
    return r;
}

//- `mpirun -np np pisoFoamLike -parallel` on `dir`.
inline CommandResult runParallel(int np, const std::filesystem::path& dir)
{
    return run(mpirun(np) + bin("pisoFoamLike") + " -parallel -case " + dir.string());
}

} // namespace aqua::test
