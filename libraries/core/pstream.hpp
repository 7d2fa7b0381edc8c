// The processes of a parallel run and what they exchange, as OpenFOAM's Pstream (v1912):
// rank and size, global reductions, and the non-blocking exchange of values with the
// neighbouring subdomains across processor patches.
//
// MPI is initialised only by Pstream::init(), which ArgList::parse calls when an application
// that accepts -parallel is given it (argList.hpp); ArgList's destructor finalises it. A
// serial run never calls MPI: every function below is then the serial identity (a sum of
// one value is that value, an exchange has no neighbours), so serial results do not change.
// This lives in libraries/core, below finiteVolume (the solvers reduce their residuals,
// the fields exchange processor-patch values) and next to ArgList, which owns the MPI
// lifetime; with the BoomerAMG preconditioner (solvers/boomerAMG.cpp, through HYPRE's headers)
// it is one of the two files of AquaID that include mpi.h.
//
// An error in a parallel run: runApplication() prints it, then Pstream::abort() ends every
// process (MPI_Abort), so that no process waits for ever for one that has stopped.
#pragma once

#include "vector.hpp"

#include <functional>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

namespace aqua::Pstream
{

//- Is this a parallel run (MPI initialised by -parallel, 2 or more processes)?
bool parRun();

//- This process's rank (0 in a serial run) and the number of processes (1 in a serial run).
int myProcNo();
int nProcs();
//- Rank 0: writes the log.
inline bool master() { return myProcNo() == 0; }

//- Was the process started by an MPI launcher (mpirun, mpiexec, srun)? Read from the
//  launcher's environment (OMPI_COMM_WORLD_SIZE, PMI_SIZE, PMIX_RANK), without MPI.
bool startedByLauncher();

//- Start MPI (MPI_Init with no arguments, as MPI-2 allows); nothing if already started.
void init();
//- End MPI normally (MPI_Finalize), after the functions given to beforeFinalize (last given,
//  first called); nothing if it was never started.
void finalize();
//- Call `f` in finalize(), before MPI_Finalize (a library that needs MPI ends itself there).
void beforeFinalize(std::function<void()> f);
//- End every process of the run with `status` (MPI_Abort); nothing in a serial run.
void abort(int status);

// Reductions over all processes (the identity in a serial run)

double sum(double v);
double max(double v);
double min(double v);
long long sum(long long v);
//- The sum of `v` over the processes of lower rank (0 on process 0 and in a serial run):
//  where this process's block starts in a numbering of all processes' items.
long long exclusiveSum(long long v);
//- Element-wise sums of several values in one message (in place).
void sum(std::span<double> values);
//- The same for values held apart: each number and vector pointed to is replaced by its sum
//  over all processes (one message), e.g. sumEach({&force, &moment}, {&area}).
void sumEach(std::initializer_list<Vector*> vectors, std::initializer_list<double*> numbers = {});
void sumEach(std::initializer_list<double*> numbers);
//- Is `v` true on any process / on all processes?
bool anyOf(bool v);
bool allOf(bool v);

//- The values of the neighbouring processes: for each i, send[i] goes to process procs[i]
//  and recv[i] (sized by the caller, as many values as the neighbour sends) is filled from
//  it. Non-blocking sends and receives, all posted before any wait (no ordering between
//  neighbours can deadlock). Every process of a pair must call it at the same point of the
//  algorithm. Nothing happens for an empty list.
void exchange
(
    std::span<const int> procs,
    const std::vector<std::vector<double>>& send,
    std::vector<std::vector<double>>& recv
);

} // namespace aqua::Pstream
