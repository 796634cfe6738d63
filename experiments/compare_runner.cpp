#include "experiments/compare_runner.hpp"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>
#include <fcntl.h>
#include <iterator>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include "support/atomic_file.hpp"
#include "closed_loop/scenario_file.hpp"
#include "experiments/json_numbers.hpp"
#include "experiments/run_store.hpp"
#include "tuners/trace.hpp"
#include "tuners/tuner_registry.hpp"

#ifdef AUVTUNE_HAVE_MPI
#include <mpi.h>
#endif

namespace auvtune {

RunSpec parse_run_id(const std::string& id) {
  const auto a = id.find('/');
  const auto b = id.rfind('/');
  if (a == std::string::npos || a == b) throw std::invalid_argument("run id '" + id + "': expected controller/tuner/seed");
  RunSpec r;
  r.family = parse_family(id.substr(0, a));
  r.tuner = id.substr(a + 1, b - a - 1);
  r.deterministic = !tuners::tuner_info(r.tuner).stochastic;
  try {
    r.seed = std::stoi(id.substr(b + 1));
  } catch (const std::exception&) {
    throw std::invalid_argument("run id '" + id + "': seed must be an integer");
  }
  return r;
}

nlohmann::json worker_job(const CompareConfig& config, const std::vector<RunSpec>& runs, bool quiet) {
  nlohmann::json j;
  j["runs"] = nlohmann::json::array();
  for (const RunSpec& run : runs)
    j["runs"].push_back({{"run", run.id()}, {"fingerprint", fingerprint(run_key_of(config, run))}});
  j["out_dir"] = config.out_dir.string();
  j["budget"] = config.budget;
  j["scenario"] = scenario_assignments(config.scenario);
  // The problem's objective, its scenario set as assignments too (nothing is re-read).
  j["problem"] = config.problem;
  j["instance"] = config.instance;
  j["objective"] = {{"kind", config.objective.kind},
                    {"effort_weight", config.objective.effort_weight},
                    {"effort_reference_n2s", config.objective.effort_reference_n2s},
                    {"part_labels", config.objective.part_labels}};
  nlohmann::json set = nlohmann::json::array();
  for (const Scenario& s : config.objective.scenario_set) set.push_back(scenario_assignments(s));
  j["objective"]["scenario_set"] = set;
  j["fail_run"] = config.fail_run;
  j["crash_run"] = config.crash_run;
  j["quiet"] = quiet;
  j["early_abandoning"] = config.early_abandoning;
  return j;
}

bool run_worker_job(std::istream& in) {
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const nlohmann::json j = nlohmann::json::parse(text);
  CompareConfig config;
  config.out_dir = j.at("out_dir").get<std::string>();
  config.budget = j.at("budget").get<int>();
  config.scenario = load_scenario("", j.at("scenario").get<std::vector<std::string>>());
  config.problem = j.value("problem", std::string());
  config.instance = j.value("instance", 0);
  if (j.contains("objective")) {
    const nlohmann::json& o = j["objective"];
    config.objective.kind = o.at("kind").get<std::string>();
    config.objective.effort_weight = o.at("effort_weight").get<double>();
    config.objective.effort_reference_n2s = o.at("effort_reference_n2s").get<double>();
    config.objective.part_labels = o.at("part_labels").get<std::vector<std::string>>();
    for (const nlohmann::json& a : o.at("scenario_set"))
      config.objective.scenario_set.push_back(load_scenario("", a.get<std::vector<std::string>>()));
  }
  config.fail_run = j.value("fail_run", std::string());
  config.crash_run = j.value("crash_run", std::string());
  config.early_abandoning = j.value("early_abandoning", false);
  std::vector<RunSpec> runs;
  std::vector<std::string> fingerprints;
  for (const nlohmann::json& r : j.at("runs")) {
    runs.push_back(parse_run_id(r.at("run").get<std::string>()));
    fingerprints.push_back(r.at("fingerprint").get<std::string>());
  }
  if (runs.size() == 1) return execute_run(config, runs[0], fingerprints[0]);
  // One thread per run, their evaluations batched together (execute_run never throws).
  tuners::EvaluationBroker broker(static_cast<int>(runs.size()));
  std::vector<char> ok(runs.size(), 0);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < runs.size(); ++i)
    threads.emplace_back([&, i] {
      tuners::EvaluationBroker::Member member(&broker);  // leaves the group when the run is done
      ok[i] = execute_run(config, runs[i], fingerprints[i], &member) ? 1 : 0;
    });
  for (std::thread& t : threads) t.join();
  if (!j.value("quiet", true)) {
    const tuners::EvaluationBroker::Statistics st = broker.statistics();
    std::fprintf(stderr, "compare: worker of %zu runs from %s: %lld points in %lld batches (%.1f per batch), %lld sent after a wait\n",
                 runs.size(), runs.front().id().c_str(), static_cast<long long>(st.points),
                 static_cast<long long>(st.batches), st.batches ? static_cast<double>(st.points) / st.batches : 0.0,
                 static_cast<long long>(st.timed_out));
  }
  for (char k : ok)
    if (!k) return false;
  return true;
}

std::vector<std::vector<RunSpec>> group_runs(const std::vector<RunSpec>& pending, int runs_per_worker) {
  if (runs_per_worker < 1)
    throw std::invalid_argument("runs per worker must be >= 1, got " + std::to_string(runs_per_worker));
  std::vector<std::vector<RunSpec>> groups;
  std::map<std::string, std::size_t> open;  // family -> its group still filling
  for (const RunSpec& run : pending) {
    const std::string family = family_name(run.family);
    const auto it = open.find(family);
    if (it == open.end() || groups[it->second].size() >= static_cast<std::size_t>(runs_per_worker)) {
      open[family] = groups.size();
      groups.push_back({run});
    } else {
      groups[it->second].push_back(run);
    }
  }
  return groups;
}

namespace {

volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void on_stop_signal(int sig) { g_stop_signal = sig; }

// This process's own argv, from /proc/self/cmdline.
std::vector<std::string> own_command_line() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::vector<std::string> out;
  std::string arg;
  while (std::getline(in, arg, '\0')) out.push_back(arg);
  if (out.empty()) throw std::runtime_error("cannot read /proc/self/cmdline");
  return out;
}

std::string describe_status(int status) {
  if (WIFEXITED(status)) return "worker exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    return "worker killed by signal " + std::to_string(sig) + " (" + strsignal(sig) + ")";
  }
  return "worker ended with wait status " + std::to_string(status);
}

void report_done(const CompareConfig& config, const RunSpec& run, int done, int total, bool quiet) {
  if (quiet) return;
  const std::filesystem::path dir = run_dir(config, run);
  std::string what;
  try {
    if (std::filesystem::exists(dir / "summary.json")) {
      const nlohmann::json j = nlohmann::json::parse(read_file(dir / "summary.json"));
      char buf[160];
      std::snprintf(buf, sizeof buf, "best %.6g, validated %.6g, %d evals, %.1f s", number_of(j["best_cost"]),
                    number_of(j.contains("validated") ? j["validated"]["mean"] : j["best_cost"]),
                    j["evaluations_used"].get<int>(), number_of(j["wall_time_s"]));
      what = buf;
    } else if (std::filesystem::exists(dir / "failed.json")) {
      what = "FAILED: " + nlohmann::json::parse(read_file(dir / "failed.json")).value("message", std::string());
    }
  } catch (const std::exception& e) {
    what = std::string("(unreadable: ") + e.what() + ")";
  }
  std::fprintf(stderr, "compare: [%d/%d] %s: %s\n", done, total, run.id().c_str(), what.c_str());
}

}  // namespace

int run_in_processes(const CompareConfig& config, const std::vector<RunSpec>& pending, int processes, bool quiet,
                     int runs_per_worker) {
  const std::string argv0 = own_command_line().front();
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: waitpid returns EINTR
  struct sigaction old_int {}, old_term {};
  sigaction(SIGINT, &sa, &old_int);
  sigaction(SIGTERM, &sa, &old_term);
  g_stop_signal = 0;

  std::deque<std::vector<RunSpec>> queue;
  for (std::vector<RunSpec>& g : group_runs(pending, runs_per_worker)) queue.push_back(std::move(g));
  std::map<pid_t, std::vector<RunSpec>> active;
  int done = 0, succeeded = 0;
  const pid_t parent = ::getpid();
  while ((!queue.empty() || !active.empty()) && !g_stop_signal) {
    while (!queue.empty() && static_cast<int>(active.size()) < processes && !g_stop_signal) {
      std::vector<RunSpec> group = std::move(queue.front());
      queue.pop_front();
      // The worker gets the resolved settings on its stdin (never re-reads the scenario
      // file): written into a pipe before the fork, so the write cannot block or SIGPIPE.
      std::vector<std::string> args = {argv0, "compare", "--worker-run", group.front().id()};
      std::vector<char*> argv;
      for (std::string& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      const std::string job = worker_job(config, group, quiet).dump();
      int fds[2];
      if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe failed: ") + std::strerror(errno));
      if (::fcntl(fds[1], F_GETPIPE_SZ) < static_cast<int>(job.size()) &&
          ::fcntl(fds[1], F_SETPIPE_SZ, static_cast<int>(job.size())) < static_cast<int>(job.size()))
        throw std::runtime_error("worker job of " + std::to_string(job.size()) + " bytes does not fit a pipe");
      for (std::size_t done_bytes = 0; done_bytes < job.size();) {
        const ssize_t n = ::write(fds[1], job.data() + done_bytes, job.size() - done_bytes);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) throw std::runtime_error(std::string("writing the worker job failed: ") + std::strerror(errno));
        done_bytes += static_cast<std::size_t>(n);
      }
      ::close(fds[1]);
      std::fflush(nullptr);
      const pid_t pid = ::fork();
      if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
      if (pid == 0) {
        ::prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (::getppid() != parent) ::_exit(127);
        ::dup2(fds[0], 0);  // dup2 clears O_CLOEXEC on the new descriptor
        ::execv("/proc/self/exe", argv.data());
        std::fprintf(stderr, "compare: exec failed: %s\n", std::strerror(errno));
        ::_exit(127);
      }
      ::close(fds[0]);
      active[pid] = std::move(group);
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("waitpid failed: ") + std::strerror(errno));
    }
    const auto it = active.find(pid);
    if (it == active.end()) continue;
    const std::vector<RunSpec> group = std::move(it->second);
    active.erase(it);
    if (g_stop_signal) break;
    const bool ok_exit = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    for (const RunSpec& run : group) {
      const std::filesystem::path dir = run_dir(config, run);
      StagedDirectory::remove_leftovers(dir);  // of a worker that died while writing
      const bool written = std::filesystem::exists(dir / "summary.json") || std::filesystem::exists(dir / "failed.json");
      if (!ok_exit && !written && group.size() > 1) {
        // A run of the group crashed the worker: the unfinished ones again, one per worker,
        // so that only the crashing run is recorded as failed.
        queue.push_front({run});
        continue;
      }
      if (!ok_exit && !written) write_failed(config, run, describe_status(status));
      if (std::filesystem::exists(dir / "summary.json")) ++succeeded;
      report_done(config, run, ++done, static_cast<int>(pending.size()), quiet);
    }
  }
  if (g_stop_signal) {
    for (const auto& [pid, group] : active) ::kill(pid, SIGTERM);
    for (const auto& [pid, group] : active) {
      int status;
      while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
    }
    sigaction(SIGINT, &old_int, nullptr);
    sigaction(SIGTERM, &old_term, nullptr);
    throw std::runtime_error("interrupted by signal " + std::to_string(g_stop_signal) +
                             "; finished runs are on disk, rerun with --resume");
  }
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);
  return succeeded;
}

bool mpi_launched() {
#ifdef AUVTUNE_HAVE_MPI
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMIX_RANK") || std::getenv("PMI_SIZE");
#else
  return false;
#endif
}

MpiSession::MpiSession() {
#ifdef AUVTUNE_HAVE_MPI
  if (!mpi_launched()) return;
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) MPI_Init(nullptr, nullptr);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  active_ = true;
#endif
}

MpiSession::~MpiSession() {
#ifdef AUVTUNE_HAVE_MPI
  if (active_) MPI_Finalize();
#endif
}

std::string MpiSession::broadcast(const std::string& text) const {
#ifdef AUVTUNE_HAVE_MPI
  if (active_) {
    unsigned long long size = text.size();
    MPI_Bcast(&size, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
    std::string out = rank_ == 0 ? text : std::string(size, '\0');
    MPI_Bcast(out.data(), static_cast<int>(size), MPI_CHAR, 0, MPI_COMM_WORLD);
    return out;
  }
#endif
  return text;
}

void MpiSession::barrier() const {
#ifdef AUVTUNE_HAVE_MPI
  if (active_) MPI_Barrier(MPI_COMM_WORLD);
#endif
}

int run_on_ranks(const CompareConfig& config, const std::vector<RunSpec>& pending, const MpiSession& mpi, bool quiet) {
  int succeeded = 0, done = 0;
  const int mine = static_cast<int>((pending.size() + mpi.size() - 1 - mpi.rank()) / mpi.size());
  for (size_t i = static_cast<size_t>(mpi.rank()); i < pending.size(); i += static_cast<size_t>(mpi.size())) {
    if (execute_run(config, pending[i])) ++succeeded;
    report_done(config, pending[i], ++done, mine, quiet);
  }
  return succeeded;
}

}  // namespace auvtune
