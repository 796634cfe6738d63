// Draining the tournament's run queue (`auvtune compare`).
//
// On one machine: a pool of worker *processes*, one run per process, at most `processes`
// at a time. Each worker is this binary re-executed (/proc/self/exe) as
// `auvtune compare --worker-run <controller>/<tuner>/<seed>` with its job (worker_job: the
// parent's resolved settings) on stdin; it executes that one run (execute_run) and exits. Processes rather than threads because NLopt's
// random generator is process-global (tuners/nlopt_tuner.hpp serialises NLopt runs of one
// process behind a mutex), and because a run that crashes (abort, segfault) then takes
// only its own process down: the parent records it as failed (failed.json with the signal)
// and carries on. Workers die with the parent (PR_SET_PDEATHSIG), so a killed compare
// leaves no orphans; a run is either complete on disk or absent.
//
// Under MPI (built with AUVTUNE_HAVE_MPI and started by mpirun): every rank computes the
// same pending list, rank r executes the pending runs i with i mod size == r in its own
// process (a static round-robin: the order is fixed, so which rank ran a run never changes
// its result), then all ranks meet at a barrier and rank 0 writes the tables.
//
// Every run uses one thread (threads = 1): its result does not depend on the schedule.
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
nlohmann::json worker_job(const CompareConfig& config, const RunSpec& run);
// Executes the job read from `in`; returns true if the run succeeded.
bool run_worker_job(std::istream& in);

// Runs `pending` in worker processes; returns how many succeeded. Throws
// std::runtime_error("interrupted") after SIGINT/SIGTERM (children are stopped first).
int run_in_processes(const CompareConfig& config, const std::vector<RunSpec>& pending, int processes, bool quiet);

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
