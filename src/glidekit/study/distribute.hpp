// Spreading independent cases over threads and MPI ranks: the one place glidekit talks MPI.
//
// distribute(pending, jobs, evaluate, done) evaluates every case index of `pending` once and
// hands each result to `done` on rank 0. Without MPI (or with one rank) `jobs` threads take
// the next case from a shared counter. Under `mpirun -n N` (or `srun`) rank 0 is the
// dispatcher: its main thread hands out batches of cases to whichever rank asks (dynamic load
// balancing: cases differ in cost; guided self-scheduling [Polychronopoulos87], so the
// batches shrink to one case at the tail), while `jobs` threads of rank 0 (default 1)
// evaluate cases too; every other rank evaluates its batch one case at a time and asks for the
// next batch, with the results so far, before it starts the batch's last case. No rank spins
// while it waits (polls with sleeps). GLIDEKIT_DISTRIBUTE_STATS=1: each rank prints where its
// time went (cases, evaluating, waiting, start-up) on stderr. Results travel as JSON text
// (nlohmann's doubles round-trip exactly), so a result is the same bytes whichever rank
// computed it.
//
// The MPI session is started only when the process was launched by an MPI launcher with more
// than one rank (Open MPI's OMPI_COMM_WORLD_SIZE, PMI/PMIx's PMI_SIZE); a build without MPI
// refuses to run under such a launcher (every rank would run every case).
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "glidekit/study/sweep.hpp"

namespace glidekit::study::parallel {

/// Whether this build has MPI (GLIDEKIT_HAVE_MPI).
bool mpi_built();

/// Start the process's MPI session (once; finalized at exit) when launched by an MPI launcher
/// with more than one rank; the commands that spread cases over ranks (sweep, montecarlo) call
/// it, others run as independent copies. Throws InputError in a build without MPI launched with
/// more than one rank. Before start() (or when not launched) rank() is 0 and size() 1.
void start();
int rank();
int size();

/// Ranks the launcher says it started (1 when not launched by one), from the environment.
int launched_ranks();

/// Evaluate every index in `pending` once (in any order, on any rank or thread); `done(index,
/// result)` runs on rank 0 only, one call at a time. `evaluate` must not throw InputError or
/// RunError (it records them in the result); anything else it throws stops the distribution
/// and is rethrown on rank 0 (on another rank it aborts the MPI job). On ranks other than 0,
/// returns when rank 0 has no more cases. Ranks other than 0 must call it with the same
/// arguments except `pending` (which only rank 0 reads).
void distribute(const std::vector<std::size_t>& pending, unsigned jobs,
                const std::function<CaseResult(std::size_t)>& evaluate,
                const std::function<void(std::size_t, CaseResult&&)>& done);

/// CaseResult <-> JSON (as journal lines and MPI messages carry it).
nlohmann::json to_json(const CaseResult& r);
CaseResult case_result_from_json(const nlohmann::json& j);

}  // namespace glidekit::study::parallel
