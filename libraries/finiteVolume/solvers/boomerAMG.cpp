#include "boomerAMG.hpp"

#include "error.hpp"
#include "pstream.hpp"

// No C++ bindings of MPI (HYPRE's headers include mpi.h)
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <HYPRE.h>
#include <HYPRE_parcsr_ls.h>
#include <mpi.h>

#include <algorithm>
#include <deque>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

namespace aqua
{

namespace
{

//- Stop with the name of the hypre call that failed and hypre's description of the error.
void check(HYPRE_Int error, const char* call)
{
    if (error == 0) return;
    char description[256] = {};
    HYPRE_DescribeError(error, description);
    HYPRE_ClearAllErrors();
    throw FatalError(std::string("BoomerAMG: ") + call + " failed (hypre error " + std::to_string(error) + ": "
                     + description + ")");
}

bool mpiFinalized()
{
    int finalized = 0;
    MPI_Finalized(&finalized);
    return finalized != 0;
}

//- MPI (started here in a serial run) and hypre, once per process; both end in Pstream::finalize.
void startHypre()
{
    static bool started = false;
    if (started) return;
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised) Pstream::init();
    check(HYPRE_Init(), "HYPRE_Init");
    Pstream::beforeFinalize([] { HYPRE_Finalize(); });
    started = true;
}


//- The coupled coefficients of A's interfaces, columns in the numbering of all processes'
//  cells from `first` (one exchange per interface).
std::vector<CoupledCoefficient> coupledCoefficients(const LduMatrix& A, long long first)
{
    std::vector<long long> globalCells(std::size_t(A.size()));
    std::iota(globalCells.begin(), globalCells.end(), first);
    std::vector<CoupledCoefficient> coupled;
    for (const auto& interface : A.interfaces()) interface->appendCoupledCoefficients(globalCells, coupled);
    return coupled;
}

bool sameCoupling(const std::vector<CoupledCoefficient>& a, const std::vector<CoupledCoefficient>& b)
{
    const auto equal = [](const CoupledCoefficient& x, const CoupledCoefficient& y)
    {
        return x.row == y.row && x.column == y.column && x.value == y.value;
    };
    return std::equal(a.begin(), a.end(), b.begin(), b.end(), equal);
}

//- What a hierarchy is built from: a matrix's addressing and coefficients (this process's rows;
//  `lower` empty for a symmetric matrix), and its interfaces' coefficients in the global
//  numbering.
struct MatrixCopy
{
    std::vector<label> lowerAddr, upperAddr;
    std::vector<double> diag, upper, lower;
    std::vector<CoupledCoefficient> coupled;
    long long first = 0;        // this process's first row in the global numbering

    MatrixCopy(const LduMatrix& A, long long firstRow, std::vector<CoupledCoefficient> coupledCoeffs)
    :
        lowerAddr(A.addressing().lowerAddr()),
        upperAddr(A.addressing().upperAddr()),
        diag(A.diag()),
        upper(A.upper()),
        lower(A.symmetric() ? std::vector<double>() : A.lower()),
        coupled(std::move(coupledCoeffs)),
        first(firstRow)
    {}

    const std::vector<double>& lowerOrUpper() const { return lower.empty() ? upper : lower; }

    //- The same matrix as A on this process, its interfaces aside (no copy made).
    bool sameRows(const LduMatrix& A, long long firstRow) const
    {
        return first == firstRow && lower.empty() == A.symmetric()
            && lowerAddr == A.addressing().lowerAddr() && upperAddr == A.addressing().upperAddr()
            && diag == A.diag() && upper == A.upper() && (lower.empty() || lower == A.lower());
    }
};


class BoomerAMGPreconditioner final : public Preconditioner
{
public:
    explicit BoomerAMGPreconditioner(const MatrixCopy& A)
    {
        startHypre();
        const label n = label(A.diag.size());
        const long long first = A.first;
        AQUA_CHECK
        (
            first + n - 1 <= std::numeric_limits<HYPRE_BigInt>::max(),
            "BoomerAMG: more cells than hypre's 32-bit row numbers hold"
        );
        lower_ = HYPRE_BigInt(first);
        upper_ = HYPRE_BigInt(first + n - 1);
        rows_.resize(std::size_t(n));
        std::iota(rows_.begin(), rows_.end(), lower_);

        double diagSum = 0;
        for (const double d : A.diag) diagSum += d;
        sign_ = Pstream::sum(diagSum) < 0 ? -1.0 : 1.0;

        assemble(A);
        createVector(b_, parB_);
        createVector(x_, parX_);

        check(HYPRE_BoomerAMGCreate(&amg_), "HYPRE_BoomerAMGCreate");
        HYPRE_BoomerAMGSetPrintLevel(amg_, 0);
        HYPRE_BoomerAMGSetMaxIter(amg_, 1);         // one V-cycle per application
        HYPRE_BoomerAMGSetTol(amg_, 0.0);
        HYPRE_BoomerAMGSetCoarsenType(amg_, 10);    // HMIS
        HYPRE_BoomerAMGSetInterpType(amg_, 6);      // extended+i
        HYPRE_BoomerAMGSetPMaxElmts(amg_, 4);
        HYPRE_BoomerAMGSetStrongThreshold(amg_, 0.5);
        HYPRE_BoomerAMGSetCycleRelaxType(amg_, 13, 1);  // l1 Gauss-Seidel, forward, down
        HYPRE_BoomerAMGSetCycleRelaxType(amg_, 14, 2);  // l1 Gauss-Seidel, backward, up
        HYPRE_BoomerAMGSetCycleRelaxType(amg_, 9, 3);   // Gaussian elimination, coarsest
        HYPRE_BoomerAMGSetNumSweeps(amg_, 1);
        check(HYPRE_BoomerAMGSetup(amg_, parA_, parB_, parX_), "HYPRE_BoomerAMGSetup");
    }

    ~BoomerAMGPreconditioner() override
    {
        if (mpiFinalized()) return;     // (hypre's memory went with MPI at the end of the run)
        if (amg_) HYPRE_BoomerAMGDestroy(amg_);
        if (x_) HYPRE_IJVectorDestroy(x_);
        if (b_) HYPRE_IJVectorDestroy(b_);
        if (A_) HYPRE_IJMatrixDestroy(A_);
    }

    BoomerAMGPreconditioner(const BoomerAMGPreconditioner&) = delete;
    BoomerAMGPreconditioner& operator=(const BoomerAMGPreconditioner&) = delete;

    void precondition(std::span<double> w, std::span<const double> r) const override
    {
        const HYPRE_Int n = HYPRE_Int(rows_.size());
        buffer_.assign(r.begin(), r.end());
        if (sign_ < 0) for (double& v : buffer_) v = -v;
        check(HYPRE_IJVectorSetValues(b_, n, rows_.data(), buffer_.data()), "HYPRE_IJVectorSetValues");
        std::fill(buffer_.begin(), buffer_.end(), 0.0);
        check(HYPRE_IJVectorSetValues(x_, n, rows_.data(), buffer_.data()), "HYPRE_IJVectorSetValues");
        check(HYPRE_BoomerAMGSolve(amg_, parA_, parB_, parX_), "HYPRE_BoomerAMGSolve");
        check(HYPRE_IJVectorGetValues(x_, n, rows_.data(), w.data()), "HYPRE_IJVectorGetValues");
        if (sign_ < 0) for (double& v : w) v = -v;
    }

private:
    //- A's rows (times sign_) into a hypre ParCSR matrix: this process's rows lower_..upper_.
    void assemble(const MatrixCopy& A)
    {
        const std::size_t n = rows_.size();
        const long long first = A.first;
        const auto& l = A.lowerAddr;
        const auto& u = A.upperAddr;
        const auto& coupled = A.coupled;
        const auto& lower = A.lowerOrUpper();

        // Row sizes (diagonal block: this process's columns; off-diagonal block: the others)
        std::vector<HYPRE_Int> nDiag(n, 1), nOffd(n, 0);
        for (std::size_t f = 0; f < l.size(); ++f)
        {
            ++nDiag[std::size_t(l[f])];
            ++nDiag[std::size_t(u[f])];
        }
        for (const auto& c : coupled) ++nOffd[std::size_t(c.row)];
        std::vector<HYPRE_Int> start(n + 1, 0);
        for (std::size_t c = 0; c < n; ++c) start[c + 1] = start[c] + nDiag[c] + nOffd[c];

        std::vector<HYPRE_BigInt> columns(static_cast<std::size_t>(start[n]));
        std::vector<double> values(static_cast<std::size_t>(start[n]));
        std::vector<HYPRE_Int> filled(start.begin(), start.end() - 1);
        const auto put = [&](std::size_t row, long long column, double value)
        {
            const std::size_t k = std::size_t(filled[row]++);
            columns[k] = HYPRE_BigInt(column);
            values[k] = sign_ * value;
        };
        for (std::size_t c = 0; c < n; ++c) put(c, first + (long long)c, A.diag[c]);
        for (std::size_t f = 0; f < l.size(); ++f)
        {
            put(std::size_t(l[f]), first + u[f], A.upper[f]);
            put(std::size_t(u[f]), first + l[f], lower[f]);
        }
        for (const auto& c : coupled) put(std::size_t(c.row), c.column, c.value);

        std::vector<HYPRE_Int> nColumns(n);
        for (std::size_t c = 0; c < n; ++c) nColumns[c] = nDiag[c] + nOffd[c];

        check(HYPRE_IJMatrixCreate(MPI_COMM_WORLD, lower_, upper_, lower_, upper_, &A_), "HYPRE_IJMatrixCreate");
        check(HYPRE_IJMatrixSetObjectType(A_, HYPRE_PARCSR), "HYPRE_IJMatrixSetObjectType");
        check(HYPRE_IJMatrixSetDiagOffdSizes(A_, nDiag.data(), nOffd.data()), "HYPRE_IJMatrixSetDiagOffdSizes");
        check(HYPRE_IJMatrixInitialize(A_), "HYPRE_IJMatrixInitialize");
        if (n > 0)
        {
            check(HYPRE_IJMatrixSetValues(A_, HYPRE_Int(n), nColumns.data(), rows_.data(), columns.data(), values.data()),
                  "HYPRE_IJMatrixSetValues");
        }
        check(HYPRE_IJMatrixAssemble(A_), "HYPRE_IJMatrixAssemble");
        check(HYPRE_IJMatrixGetObject(A_, reinterpret_cast<void**>(&parA_)), "HYPRE_IJMatrixGetObject");
    }

    void createVector(HYPRE_IJVector& v, HYPRE_ParVector& par)
    {
        check(HYPRE_IJVectorCreate(MPI_COMM_WORLD, lower_, upper_, &v), "HYPRE_IJVectorCreate");
        check(HYPRE_IJVectorSetObjectType(v, HYPRE_PARCSR), "HYPRE_IJVectorSetObjectType");
        check(HYPRE_IJVectorInitialize(v), "HYPRE_IJVectorInitialize");
        const std::vector<double> zero(rows_.size(), 0.0);
        if (!rows_.empty())
        {
            check(HYPRE_IJVectorSetValues(v, HYPRE_Int(rows_.size()), rows_.data(), zero.data()), "HYPRE_IJVectorSetValues");
        }
        check(HYPRE_IJVectorAssemble(v), "HYPRE_IJVectorAssemble");
        check(HYPRE_IJVectorGetObject(v, reinterpret_cast<void**>(&par)), "HYPRE_IJVectorGetObject");
    }

    HYPRE_BigInt lower_ = 0, upper_ = -1;
    std::vector<HYPRE_BigInt> rows_;
    double sign_ = 1;
    HYPRE_IJMatrix A_ = nullptr;
    HYPRE_ParCSRMatrix parA_ = nullptr;
    HYPRE_IJVector b_ = nullptr, x_ = nullptr;
    HYPRE_ParVector parB_ = nullptr, parX_ = nullptr;
    HYPRE_Solver amg_ = nullptr;
    mutable std::vector<double> buffer_;
};

//- The hierarchies of the last two matrices (PISO solves the same p matrix in every corrector of a
//  step; U's, when BoomerAMG preconditions it too, comes in between), each with the copy of
//  the matrix it was built from.
struct CacheEntry
{
    MatrixCopy matrix;
    std::shared_ptr<const BoomerAMGPreconditioner> amg;
};

std::deque<CacheEntry>& cache()
{
    static std::deque<CacheEntry> entries;
    return entries;
}

constexpr std::size_t cacheSize = 2;

//- A cached hierarchy, shared.
class SharedBoomerAMG final : public Preconditioner
{
public:
    explicit SharedBoomerAMG(std::shared_ptr<const BoomerAMGPreconditioner> amg) : amg_(std::move(amg)) {}

    void precondition(std::span<double> w, std::span<const double> r) const override
    {
        amg_->precondition(w, r);
    }

private:
    std::shared_ptr<const BoomerAMGPreconditioner> amg_;
};

} // namespace


std::unique_ptr<Preconditioner> makeBoomerAMGPreconditioner(const LduMatrix& A)
{
    static bool clearAtFinalize = false;
    const long long first = Pstream::exclusiveSum(A.size());
    const std::vector<CoupledCoefficient> coupled = coupledCoefficients(A, first);
    auto& entries = cache();
    // Every process looks up the same entry: reused only when it is the same matrix on all.
    for (std::size_t k = 0; k < cacheSize; ++k)
    {
        const bool same = k < entries.size() && entries[k].matrix.sameRows(A, first)
                       && sameCoupling(entries[k].matrix.coupled, coupled);
        if (Pstream::allOf(same)) return std::make_unique<SharedBoomerAMG>(entries[k].amg);
    }
    MatrixCopy matrix(A, first, coupled);
    auto amg = std::make_shared<const BoomerAMGPreconditioner>(matrix);
    if (!clearAtFinalize)
    {
        // after startHypre's HYPRE_Finalize was registered, so called before it
        Pstream::beforeFinalize([] { cache().clear(); });
        clearAtFinalize = true;
    }
    entries.push_front({std::move(matrix), amg});
    if (entries.size() > cacheSize) entries.pop_back();
    return std::make_unique<SharedBoomerAMG>(std::move(amg));
}

} // namespace aqua
