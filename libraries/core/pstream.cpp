#include "pstream.hpp"

#include "error.hpp"

// No C++ bindings (removed in MPI-3; only the C API is used).
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <cstdlib>
#include <utility>
#include <vector>

namespace aqua::Pstream
{

namespace
{

bool initialised = false;   // by init(), until finalize()
int rank = 0;
int size = 1;

constexpr int exchangeTag = 1;

std::vector<std::function<void()>>& finalizeHooks()
{
    static std::vector<std::function<void()>> hooks;
    return hooks;
}

} // namespace

bool parRun()
{
    return initialised && size > 1;
}

int myProcNo()
{
    return rank;
}

int nProcs()
{
    return size;
}

bool startedByLauncher()
{
    for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    {
        if (std::getenv(var)) return true;
    }
    return false;
}

void init()
{
    if (initialised) return;
    int already = 0;
    MPI_Initialized(&already);
    if (!already && MPI_Init(nullptr, nullptr) != MPI_SUCCESS)
    {
        throw FatalError("MPI_Init failed: the MPI library could not start the parallel run");
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    initialised = true;
}

void beforeFinalize(std::function<void()> f)
{
    finalizeHooks().push_back(std::move(f));
}

void finalize()
{
    if (!initialised) return;
    auto& hooks = finalizeHooks();
    while (!hooks.empty())
    {
        const std::function<void()> f = std::move(hooks.back());
        hooks.pop_back();
        f();
    }
    MPI_Finalize();
    initialised = false;
    rank = 0;
    size = 1;
}

void abort(int status)
{
    if (!parRun()) return;      // (MPI started by a library in a serial run: nobody to stop)
    MPI_Abort(MPI_COMM_WORLD, status);
}

double sum(double v)
{
    if (!parRun()) return v;
    double r = 0;
    MPI_Allreduce(&v, &r, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    return r;
}

double max(double v)
{
    if (!parRun()) return v;
    double r = 0;
    MPI_Allreduce(&v, &r, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    return r;
}

double min(double v)
{
    if (!parRun()) return v;
    double r = 0;
    MPI_Allreduce(&v, &r, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
    return r;
}

long long sum(long long v)
{
    if (!parRun()) return v;
    long long r = 0;
    MPI_Allreduce(&v, &r, 1, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
    return r;
}

long long exclusiveSum(long long v)
{
    if (!parRun()) return 0;
    long long r = 0;
    MPI_Exscan(&v, &r, 1, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
    return myProcNo() == 0 ? 0 : r;     // (MPI_Exscan leaves rank 0's result undefined)
}

void sum(std::span<double> values)
{
    if (!parRun() || values.empty()) return;
    MPI_Allreduce(MPI_IN_PLACE, values.data(), int(values.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
}

void sumEach(std::initializer_list<Vector*> vectors, std::initializer_list<double*> numbers)
{
    if (!parRun()) return;
    std::vector<double> values;
    values.reserve(3 * vectors.size() + numbers.size());
    for (const Vector* v : vectors) for (int c = 0; c < 3; ++c) values.push_back((*v)[c]);
    for (const double* x : numbers) values.push_back(*x);
    sum(values);
    std::size_t k = 0;
    for (Vector* v : vectors) for (int c = 0; c < 3; ++c) (*v)[c] = values[k++];
    for (double* x : numbers) *x = values[k++];
}

void sumEach(std::initializer_list<double*> numbers)
{
    sumEach({}, numbers);
}

bool anyOf(bool v)
{
    if (!parRun()) return v;
    int in = v ? 1 : 0, out = 0;
    MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD);
    return out != 0;
}

bool allOf(bool v)
{
    if (!parRun()) return v;
    int in = v ? 1 : 0, out = 0;
    MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_LAND, MPI_COMM_WORLD);
    return out != 0;
}

void exchange
(
    std::span<const int> procs,
    const std::vector<std::vector<double>>& send,
    std::vector<std::vector<double>>& recv
)
{
    if (procs.empty()) return;
    AQUA_CHECK(parRun(), "Pstream::exchange with neighbours in a serial run");
    AQUA_CHECK(send.size() == procs.size() && recv.size() == procs.size(), "one send and one receive buffer per neighbour");
    std::vector<MPI_Request> requests(2 * procs.size(), MPI_REQUEST_NULL);
    for (std::size_t i = 0; i < procs.size(); ++i)
    {
        MPI_Irecv(recv[i].data(), int(recv[i].size()), MPI_DOUBLE, procs[i], exchangeTag, MPI_COMM_WORLD, &requests[i]);
    }
    for (std::size_t i = 0; i < procs.size(); ++i)
    {
        // MPI_Isend takes a non-const buffer in MPI-2 headers; it only reads it.
        MPI_Isend(const_cast<double*>(send[i].data()), int(send[i].size()), MPI_DOUBLE, procs[i], exchangeTag,
                  MPI_COMM_WORLD, &requests[procs.size() + i]);
    }
    std::vector<MPI_Status> statuses(requests.size());
    if (MPI_Waitall(int(requests.size()), requests.data(), statuses.data()) != MPI_SUCCESS)
    {
        throw FatalError("MPI: the exchange with the neighbouring processes failed");
    }
    for (std::size_t i = 0; i < procs.size(); ++i)
    {
        int count = 0;
        MPI_Get_count(&statuses[i], MPI_DOUBLE, &count);
        AQUA_CHECK
        (
            std::size_t(count) == recv[i].size(),
            "process " + std::to_string(procs[i]) + " sent " + std::to_string(count) + " values, "
          + std::to_string(recv[i].size()) + " expected (processor patches that do not match)"
        );
    }
}

} // namespace aqua::Pstream
