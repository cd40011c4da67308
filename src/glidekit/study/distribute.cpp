#include "glidekit/study/distribute.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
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
};

#ifdef GLIDEKIT_HAVE_MPI
void finalize_mpi() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}
#endif

Session make_session() {
  Session out;
  const int launched = launched_ranks();
  if (launched <= 1) return out;
#ifdef GLIDEKIT_HAVE_MPI
  int provided = 0;
  // Only the main thread calls MPI; rank 0's evaluating threads do not.
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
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
constexpr int kTagResult = 1;  // rank > 0 -> 0: "[index, result]" or "" (first request)
constexpr int kTagWork = 2;    // 0 -> rank > 0: the next index, or -1 (no more)

void dispatch(const std::vector<std::size_t>& pending, unsigned jobs,
              const std::function<CaseResult(std::size_t)>& evaluate,
              const std::function<void(std::size_t, CaseResult&&)>& done, int size) {
  std::mutex queue_mutex, done_mutex;
  std::size_t next = 0;
  std::atomic<bool> stop{false};
  std::exception_ptr failure;
  const auto take = [&]() -> std::optional<std::size_t> {
    std::lock_guard<std::mutex> lock(queue_mutex);
    if (stop || next >= pending.size()) return std::nullopt;
    return pending[next++];
  };
  // Rank 0's own evaluating threads, beside the dispatcher (this, the main thread).
  std::exception_ptr local_failure;
  std::thread local([&] {
    run_threads(take, std::max(1u, jobs), evaluate, done, done_mutex, local_failure, stop);
  });
  int active = size - 1;  // ranks not yet told to stop
  while (active > 0) {
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, kTagResult, MPI_COMM_WORLD, &flag, &st);
    if (!flag) {
      // Polling with a short sleep: a blocking receive in Open MPI spins and would take a
      // core from the evaluating threads.
      std::this_thread::sleep_for(std::chrono::microseconds(100));
      continue;
    }
    int len = 0;
    MPI_Get_count(&st, MPI_CHAR, &len);
    std::string msg(static_cast<std::size_t>(len), '\0');
    MPI_Recv(msg.data(), len, MPI_CHAR, st.MPI_SOURCE, kTagResult, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    // The next case first, so that the rank works while this one's result is journalled.
    const std::optional<std::size_t> k = take();
    const long long work = k ? static_cast<long long>(*k) : -1;
    MPI_Send(&work, 1, MPI_LONG_LONG, st.MPI_SOURCE, kTagWork, MPI_COMM_WORLD);
    if (!k) --active;
    if (!msg.empty() && !stop) {
      try {
        const json j = json::parse(msg);
        std::lock_guard<std::mutex> lock(done_mutex);
        done(j.at(0).get<std::size_t>(), case_result_from_json(j.at(1)));
      } catch (...) {
        if (!failure) failure = std::current_exception();
        stop = true;
      }
    }
  }
  local.join();
  if (local_failure) std::rethrow_exception(local_failure);
  if (failure) std::rethrow_exception(failure);
}

void serve(const std::function<CaseResult(std::size_t)>& evaluate) {
  std::string msg;  // the first request carries no result
  for (;;) {
    MPI_Send(msg.data(), static_cast<int>(msg.size()), MPI_CHAR, 0, kTagResult, MPI_COMM_WORLD);
    long long work = -1;
    MPI_Recv(&work, 1, MPI_LONG_LONG, 0, kTagWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (work < 0) return;
    try {
      const auto k = static_cast<std::size_t>(work);
      msg = json::array({k, to_json(evaluate(k))}).dump();
    } catch (const std::exception& e) {
      std::cerr << fmt::format("glidekit: rank {}: internal error: {}\n", session().rank, e.what());
      MPI_Abort(MPI_COMM_WORLD, 1);
    }
  }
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
    if (s.rank == 0)
      dispatch(pending, jobs, evaluate, done, s.size);
    else
      serve(evaluate);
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
