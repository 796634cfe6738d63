// Draining the tournament's run queue (`auvtune compare`).
//
// On one machine: a pool of worker *processes*, at most `processes` at a time. Each worker
// is this binary re-executed (/proc/self/exe) as `auvtune compare --worker-run <first run>`
// with its job (worker_job: the runs and the parent's resolved settings) on stdin; it
// executes them and exits. A worker gets a group of up to `runs_per_worker` runs of one
// controller family (group_runs), each run in its own thread, their evaluations packed
// into shared SIMD batches by an evaluation broker (tuners/evaluation_broker.hpp): a
// sequential tuner then runs at the batched rollout's speed, and every run's result is
// the one it has alone, bit for bit (compare_test checks it). Processes rather than
// threads for the pool because a run that crashes (abort, segfault) then takes only its
// own process down: the parent records it as failed (failed.json with the signal) and
// carries on; the unfinished runs of a crashed group are done again one per worker, so
// only the run that crashes fails. Workers die with the parent (PR_SET_PDEATHSIG), so a
// killed compare leaves no orphans; a run is either complete on disk or absent.
//
// Under MPI (built with AUVTUNE_HAVE_MPI and started by mpirun): every rank computes the
// same pending list, rank r executes the pending runs i with i mod size == r in its own
// process (a static round-robin: the order is fixed, so which rank ran a run never changes
// its result), then all ranks meet at a barrier and rank 0 writes the tables.
//
// Every run uses one thread (threads = 1): its result does not depend on the schedule.
// The wall time a run reports includes its waits for the batches of its group.
#pragma once

#include <istream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/compare_plan.hpp"

namespace auvtune {

// Parses "smc/pso/3"; throws std::invalid_argument.
RunSpec parse_run_id(const std::string& id);

// What a worker process reads on its stdin: the run, its expected fingerprint and the
// resolved settings (the scenario as scenario_assignments, so a worker never re-reads the
// scenario file, and an edit of that file during a compare changes nothing).
// `quiet`: the worker prints nothing (else one line on how its runs' points were batched).
nlohmann::json worker_job(const CompareConfig& config, const std::vector<RunSpec>& runs, bool quiet = true);
// Executes the job read from `in` (several runs: one thread each, one broker); returns
// true if every run succeeded.
bool run_worker_job(std::istream& in);

// `pending` in groups of at most `runs_per_worker` runs of one controller family (runs of
// one family share the objective a broker needs), in the order of each group's first run.
std::vector<std::vector<RunSpec>> group_runs(const std::vector<RunSpec>& pending, int runs_per_worker);

// Runs `pending` in worker processes, `runs_per_worker` runs per worker (group_runs);
// returns how many succeeded. Throws std::runtime_error("interrupted") after SIGINT/SIGTERM
// (children are stopped first).
int run_in_processes(const CompareConfig& config, const std::vector<RunSpec>& pending, int processes, bool quiet,
                     int runs_per_worker = 1);

// MPI: whether this process was started by mpirun (and the binary has MPI support).
bool mpi_launched();

// The MPI session of one compare (MPI_Init / MPI_Finalize). rank 0, size 1 without MPI.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  void barrier() const;
  // Rank 0's `text` on every rank.
  std::string broadcast(const std::string& text) const;

 private:
  int rank_ = 0, size_ = 1;
  bool active_ = false;
};

// The MPI drain: this rank's share of `pending`, in-process; returns how many succeeded.
int run_on_ranks(const CompareConfig& config, const std::vector<RunSpec>& pending, const MpiSession& mpi, bool quiet);

}  // namespace auvtune
