#include "glidekit/study/distribute.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <iostream>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "glidekit/core/error.hpp"

#ifdef GLIDEKIT_HAVE_MPI
#include <mpi.h>
#endif

namespace glidekit::study::parallel {

using nlohmann::json;

bool mpi_built() {
#ifdef GLIDEKIT_HAVE_MPI
  return true;
#else
  return false;
#endif
}

int launched_ranks() {
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE", "MPI_LOCALNRANKS"}) {
    const char* v = std::getenv(var);
    if (v && *v) {
      const int n = std::atoi(v);
      if (n > 0) return n;
    }
  }
  return 1;
}

json to_json(const CaseResult& r) {
  return {{"feasible", r.feasible},
          {"reason", r.reason},
          {"input_error", r.input_error},
          {"metrics", r.metrics}};
}

CaseResult case_result_from_json(const json& j) {
  CaseResult r;
  r.feasible = j.at("feasible").get<bool>();
  r.reason = j.at("reason").get<std::string>();
  r.metrics = j.at("metrics");
  r.input_error = j.value("input_error", false);
  return r;
}

namespace {

struct Session {
  int rank = 0;
  int size = 1;
  bool mpi = false;
  double init_s = 0;  // wall time of MPI_Init_thread
};

// What one rank did in distribute(), for GLIDEKIT_DISTRIBUTE_STATS.
struct RankStats {
  std::size_t cases = 0;
  double evaluating_s = 0;      // wall time inside evaluate
  double evaluating_cpu_s = 0;  // CPU time of the evaluating thread(s) inside evaluate
  double waiting_s = 0;         // wall time waiting for rank 0 (ranks other than 0)
};

#ifdef GLIDEKIT_HAVE_MPI
double cpu_s(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
double process_cpu_s() {
  return cpu_s(CLOCK_PROCESS_CPUTIME_ID);
}
double thread_cpu_s() {
  return cpu_s(CLOCK_THREAD_CPUTIME_ID);
}

void finalize_mpi() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (finalized) return;
  // The ranks that finish first (every rank but 0, while rank 0 writes the outputs) wait here
  // with a sleep between polls: MPI_Finalize's own synchronisation spins at full speed.
  MPI_Request req;
  MPI_Ibarrier(MPI_COMM_WORLD, &req);
  int flag = 0;
  MPI_Test(&req, &flag, MPI_STATUS_IGNORE);
  while (!flag) {
    std::this_thread::sleep_for(std::chrono::microseconds(200));
    MPI_Test(&req, &flag, MPI_STATUS_IGNORE);
  }
  MPI_Finalize();
}
#endif

Session make_session() {
  Session out;
  const int launched = launched_ranks();
  if (launched <= 1) return out;
#ifdef GLIDEKIT_HAVE_MPI
  int provided = 0;
  // Only the main thread calls MPI; rank 0's evaluating threads do not.
  const auto t0 = std::chrono::steady_clock::now();
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  out.init_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  MPI_Comm_rank(MPI_COMM_WORLD, &out.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &out.size);
  out.mpi = true;
  std::atexit(finalize_mpi);
#else
  throw InputError(fmt::format(
      "this glidekit was built without MPI, but the launcher started {} ranks: each would run "
      "every case and write the same files; run one process (--jobs N for threads), or rebuild "
      "with Open MPI (scripts/install-deps; CMake finds it)",
      launched));
#endif
  return out;
}

std::mutex session_mutex;
std::optional<Session> started;

const Session& session() {
  static const Session single;
  std::lock_guard<std::mutex> lock(session_mutex);
  return started ? *started : single;
}

// Threads of this process: each takes the next pending case until none is left or one fails.
void run_threads(const std::function<std::optional<std::size_t>()>& take, unsigned jobs,
                 const std::function<CaseResult(std::size_t)>& evaluate,
                 const std::function<void(std::size_t, CaseResult&&)>& done, std::mutex& done_mutex,
                 std::exception_ptr& failure, std::atomic<bool>& stop) {
  std::mutex failure_mutex;
  auto worker = [&] {
    while (!stop) {
      const std::optional<std::size_t> k = take();
      if (!k) return;
      try {
        CaseResult r = evaluate(*k);
        std::lock_guard<std::mutex> lock(done_mutex);
        done(*k, std::move(r));
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        stop = true;
        return;
      }
    }
  };
  std::vector<std::thread> threads;
  for (unsigned i = 1; i < jobs; ++i) threads.emplace_back(worker);
  worker();  // this thread is one of the workers
  for (auto& t : threads) t.join();
}

#ifdef GLIDEKIT_HAVE_MPI
constexpr int kTagResult = 1;  // rank > 0 -> 0: {"results": [[index, result], ...], "more": bool}
constexpr int kTagWork = 2;    // 0 -> rank > 0: a batch of indices (none: no more)
constexpr int kMaxBatch = 16;  // indices in one batch

// Waits for a request without spinning: Open MPI's blocking waits poll the network at full
// speed, taking a core from the evaluating threads (rank 0's, or another rank's on the same
// node) for as long as they wait.
void wait_politely(MPI_Request& req, MPI_Status* st, double& waited_s) {
  const auto t0 = std::chrono::steady_clock::now();
  int flag = 0;
  MPI_Test(&req, &flag, st);
  while (!flag) {
    std::this_thread::sleep_for(std::chrono::microseconds(50));
    MPI_Test(&req, &flag, st);
  }
  waited_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Guided self-scheduling [Polychronopoulos87]: a batch of ceil(remaining / (2 workers)) cases,
// at most kMaxBatch, so that the round trips are few while many cases are left and the last
// cases go one at a time (the tail is balanced).
std::size_t batch_size(std::size_t remaining, int workers) {
  const auto w = static_cast<std::size_t>(std::max(1, workers));
  return std::clamp<std::size_t>((remaining + 2 * w - 1) / (2 * w), 1, kMaxBatch);
}

void dispatch(const std::vector<std::size_t>& pending, unsigned jobs,
              const std::function<CaseResult(std::size_t)>& evaluate,
              const std::function<void(std::size_t, CaseResult&&)>& done, int size,
              RankStats& stats) {
  std::mutex queue_mutex, done_mutex;
  std::size_t next = 0;
  std::atomic<bool> stop{false};
  std::exception_ptr failure;
  const int workers = size - 1 + static_cast<int>(std::max(1u, jobs));
  const auto take = [&]() -> std::optional<std::size_t> {
    std::lock_guard<std::mutex> lock(queue_mutex);
    if (stop || next >= pending.size()) return std::nullopt;
    return pending[next++];
  };
  const auto take_batch = [&]() {
    std::lock_guard<std::mutex> lock(queue_mutex);
    std::vector<long long> b;
    if (stop) return b;
    const std::size_t n =
        std::min(pending.size() - next, batch_size(pending.size() - next, workers));
    for (std::size_t i = 0; i < n; ++i) b.push_back(static_cast<long long>(pending[next++]));
    return b;
  };
  // Rank 0's own evaluating threads, beside the dispatcher (this, the main thread).
  std::exception_ptr local_failure;
  std::atomic<std::size_t> local_cases{0};
  std::mutex stats_mutex;
  std::thread local([&] {
    const auto timed = [&](std::size_t k) {
      const auto t0 = std::chrono::steady_clock::now();
      const double c0 = thread_cpu_s();
      CaseResult r = evaluate(k);
      const double dc = thread_cpu_s() - c0;
      const double dt =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::lock_guard<std::mutex> lock(stats_mutex);
      stats.evaluating_s += dt;
      stats.evaluating_cpu_s += dc;
      ++local_cases;
      return r;
    };
    run_threads(take, std::max(1u, jobs), timed, done, done_mutex, local_failure, stop);
  });
  int active = size - 1;  // ranks that have not sent their last results
  long pause_us = 50;
  while (active > 0) {
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, kTagResult, MPI_COMM_WORLD, &flag, &st);
    if (!flag) {
      // Polling with a sleep that doubles while nothing comes, up to 5 ms: a blocking receive
      // in Open MPI spins and would take a core from the evaluating threads, and a fixed short
      // sleep wakes this thread thousands of times a second. The ranks ask for their next
      // batch before they start the last case of the current one, so the latency is hidden
      // behind a case.
      std::this_thread::sleep_for(std::chrono::microseconds(pause_us));
      pause_us = std::min(5000L, 2 * pause_us);
      continue;
    }
    pause_us = 50;
    int len = 0;
    MPI_Get_count(&st, MPI_CHAR, &len);
    std::string msg(static_cast<std::size_t>(len), '\0');
    MPI_Recv(msg.data(), len, MPI_CHAR, st.MPI_SOURCE, kTagResult, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    json j;
    try {
      j = json::parse(msg);
    } catch (...) {
      if (!failure) failure = std::current_exception();
      stop = true;
      j = {{"results", json::array()}, {"more", true}};
    }
    if (j.value("more", false)) {
      // The next batch first, so that the rank works while these results are journalled.
      const std::vector<long long> work = take_batch();
      MPI_Send(work.data(), static_cast<int>(work.size()), MPI_LONG_LONG, st.MPI_SOURCE, kTagWork,
               MPI_COMM_WORLD);
    } else {
      --active;
    }
    if (stop) continue;
    try {
      for (const auto& item : j.at("results")) {
        std::lock_guard<std::mutex> lock(done_mutex);
        done(item.at(0).get<std::size_t>(), case_result_from_json(item.at(1)));
      }
    } catch (...) {
      if (!failure) failure = std::current_exception();
      stop = true;
    }
  }
  local.join();
  stats.cases = local_cases;
  if (local_failure) std::rethrow_exception(local_failure);
  if (failure) std::rethrow_exception(failure);
}

// A rank other than 0: asks for a batch, evaluates it, and asks for the next one (sending the
// results so far) before it starts the batch's last case, so it never waits for rank 0 while
// there is work; the last case's result goes with the next request.
void serve(const std::function<CaseResult(std::size_t)>& evaluate, RankStats& stats) {
  json results = json::array();
  std::string out;  // the request in flight (MPI_Isend reads it until it completes)
  std::vector<long long> in(kMaxBatch);
  MPI_Request send_req = MPI_REQUEST_NULL, recv_req = MPI_REQUEST_NULL;
  const auto ask = [&](bool more) {
    out = json{{"results", results}, {"more", more}}.dump();
    results = json::array();
    MPI_Isend(out.data(), static_cast<int>(out.size()), MPI_CHAR, 0, kTagResult, MPI_COMM_WORLD,
              &send_req);
    if (more)
      MPI_Irecv(in.data(), kMaxBatch, MPI_LONG_LONG, 0, kTagWork, MPI_COMM_WORLD, &recv_req);
  };
  const auto receive = [&] {
    MPI_Status st;
    wait_politely(recv_req, &st, stats.waiting_s);
    int n = 0;
    MPI_Get_count(&st, MPI_LONG_LONG, &n);
    wait_politely(send_req, MPI_STATUS_IGNORE, stats.waiting_s);
    return std::vector<long long>(in.begin(), in.begin() + n);
  };
  ask(true);
  std::vector<long long> batch = receive();
  while (!batch.empty()) {
    std::vector<long long> next_batch;
    for (std::size_t i = 0; i < batch.size(); ++i) {
      if (i + 1 == batch.size()) ask(true);  // before the last case: the next batch
      try {
        const auto k = static_cast<std::size_t>(batch[i]);
        const auto t0 = std::chrono::steady_clock::now();
        const double c0 = thread_cpu_s();
        results.push_back(json::array({k, to_json(evaluate(k))}));
        stats.evaluating_cpu_s += thread_cpu_s() - c0;
        stats.evaluating_s +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        ++stats.cases;
      } catch (const std::exception& e) {
        std::cerr << fmt::format("glidekit: rank {}: internal error: {}\n", session().rank,
                                 e.what());
        MPI_Abort(MPI_COMM_WORLD, 1);
      }
    }
    batch = receive();
  }
  ask(false);  // the last results; rank 0 counts this rank as finished
  wait_politely(send_req, MPI_STATUS_IGNORE, stats.waiting_s);
}
#endif

}  // namespace

void start() {
  std::lock_guard<std::mutex> lock(session_mutex);
  if (!started) started = make_session();
}

int rank() {
  return session().rank;
}
int size() {
  return session().size;
}

void distribute(const std::vector<std::size_t>& pending, unsigned jobs,
                const std::function<CaseResult(std::size_t)>& evaluate,
                const std::function<void(std::size_t, CaseResult&&)>& done) {
  const Session& s = session();
#ifdef GLIDEKIT_HAVE_MPI
  if (s.mpi && s.size > 1) {
    RankStats stats;
    const double cpu0 = process_cpu_s();
    const auto t0 = std::chrono::steady_clock::now();
    if (s.rank == 0)
      dispatch(pending, jobs, evaluate, done, s.size, stats);
    else
      serve(evaluate, stats);
    // GLIDEKIT_DISTRIBUTE_STATS=1: where each rank's time went (docs/performance.md).
    if (const char* v = std::getenv("GLIDEKIT_DISTRIBUTE_STATS"); v && *v && *v != '0') {
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::cerr << fmt::format(
          "distribute: rank {}/{}: {} cases, {:.3f} s evaluating ({:.3f} s CPU), {:.3f} s "
          "waiting for work, {:.3f} s wall and {:.3f} s CPU in distribute, {:.3f} s CPU before "
          "it (MPI_Init {:.3f} s wall)\n",
          s.rank, s.size, stats.cases, stats.evaluating_s, stats.evaluating_cpu_s, stats.waiting_s,
          wall, process_cpu_s() - cpu0, cpu0, s.init_s);
    }
    return;
  }
#endif
  (void)s;
  std::mutex queue_mutex, done_mutex;
  std::size_t next = 0;
  std::atomic<bool> stop{false};
  std::exception_ptr failure;
  const auto take = [&]() -> std::optional<std::size_t> {
    std::lock_guard<std::mutex> lock(queue_mutex);
    if (next >= pending.size()) return std::nullopt;
    return pending[next++];
  };
  const unsigned threads =
      static_cast<unsigned>(std::min<std::size_t>(jobs, std::max<std::size_t>(1, pending.size())));
  run_threads(take, std::max(1u, threads), evaluate, done, done_mutex, failure, stop);
  if (failure) std::rethrow_exception(failure);
}

}  // namespace glidekit::study::parallel
