// The cases of a study over MPI ranks (study_mpi.hpp).
//
// Scheduling: rank 0's main thread is a coordinator, the only thread of any rank that calls
// MPI (MPI_THREAD_FUNNELED). Worker threads run the cases and talk to their rank's main thread
// through a queue. A shared counter by one-sided atomics (MPI_Fetch_and_op on a window of
// rank 0) would be simpler, but Debian's Open MPI 4.1 has no asynchronous progress ("OMPI
// progress: no" in ompi_info): between machines its one-sided components (pt2pt, rdma over
// TCP) progress only while the target calls MPI, and rank 0 spends its time inside a case.
// A coordinator that polls answers within a poll interval whatever rank 0 is doing, and
// carries the outcomes and the stop requests too. It sleeps between polls (no busy wait in a
// blocking MPI call).
//
// The other ranks keep a spare case in hand for each worker thread, asked for while the
// worker runs its current one, so that a worker that finishes starts the next case at once
// instead of waiting a round trip of polls; and their main threads sleep until a worker needs
// them, waking every few milliseconds only to look for rank 0's answers and stop requests.
// Near the end rank 0 gives no spares (fewer cases are left than there are workers), so that
// no case waits in one rank's hand while another rank's worker is idle.
//
// Messages (all small): a worker rank sends NEED (a worker is idle, or a spare is wanted),
// RESULT (a case's outcome as its JSON text, study_resume.hpp), INTERRUPT (a signal reached
// it) and, when its workers are done, DONE; rank 0 answers NEED with CASE (an index; -1: none
// left; -2: no spare now), DONE with BYE, and sends STOP to every rank still working after an
// interrupt. Messages between two ranks arrive in order, so a rank that waits for BYE has had
// every STOP meant for it.

#include <mpi.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>

#include "core/errors.hpp"
#include "core/interrupt.hpp"
#include "io/deck.hpp"
#include "study_mpi.hpp"

namespace trestle::app {

namespace {

enum Tag : int { need = 1, result, interrupt, done, give_case, stop, bye };

// What a NEED asks for, and what CASE answers besides an index.
enum NeedKind : long { for_idle_worker = 0, spare = 1 };
constexpr long no_case_left = -1, no_spare_now = -2;

// Rank 0's coordinator answers within this; a worker rank's main thread looks for answers this
// often while one of its workers waits for a case, and for stop requests otherwise.
constexpr auto coordinator_poll = std::chrono::milliseconds(2);
constexpr auto starving_poll = std::chrono::milliseconds(1);
constexpr auto idle_poll = std::chrono::milliseconds(10);

class MpiRuntime {
 public:
  MpiRuntime() {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    if (provided < MPI_THREAD_FUNNELED) {
      MPI_Finalize();
      throw std::runtime_error("the MPI library gives no MPI_THREAD_FUNNELED, which trestle study needs");
    }
    install_interrupt_handlers();  // ours again, whatever MPI_Init installed
  }
  ~MpiRuntime() { MPI_Finalize(); }
  MpiRuntime(const MpiRuntime&) = delete;
  MpiRuntime& operator=(const MpiRuntime&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  int rank_ = 0, size_ = 1;
};

void send_long(long v, int to, Tag tag) { MPI_Send(&v, 1, MPI_LONG, to, tag, MPI_COMM_WORLD); }
long receive_long(const MPI_Status& st) {
  long v = 0;
  MPI_Recv(&v, 1, MPI_LONG, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return v;
}
void send_text(const std::string& text, int to, Tag tag) {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}
std::string receive_text(const MPI_Status& st) {
  int n = 0;
  MPI_Get_count(&st, MPI_CHAR, &n);
  std::string text(static_cast<std::size_t>(n), '\0');
  MPI_Recv(text.data(), n, MPI_CHAR, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return text;
}
void broadcast_text(std::string& text) {
  long n = static_cast<long>(text.size());
  MPI_Bcast(&n, 1, MPI_LONG, 0, MPI_COMM_WORLD);
  text.resize(static_cast<std::size_t>(n));
  MPI_Bcast(text.data(), static_cast<int>(n), MPI_CHAR, 0, MPI_COMM_WORLD);
}
// The next message, if one has come from `from` (or any rank).
bool probe(int from, MPI_Status& st) {
  int flag = 0;
  MPI_Iprobe(from, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
  return flag != 0;
}

// The exit status main() gives an exception (apps/trestle/main.cpp), for the other ranks.
int exit_status_of(const std::exception_ptr& e) {
  try {
    std::rethrow_exception(e);
  } catch (const OutputFolderBusy&) {
    return 6;
  } catch (const InputError&) {
    return 2;
  } catch (const ModelError&) {
    return 3;
  } catch (const SolverError&) {
    return 4;
  } catch (...) {
    return 1;
  }
}

// A RESULT message: "INDEX ok|interrupted\n" and the outcome's JSON, or the interrupted case's reason.
std::string result_message(const StudySpec& study, const std::vector<StudyCase>& cases, std::size_t k, const CaseOutcome& o) {
  return std::to_string(k) +
         (o.interrupted ? " interrupted\n" + o.message : " ok\n" + case_outcome_json(study, cases[k].index, "", o));
}

int coordinate(const MpiRuntime& mpi, StudySession& session, int jobs, const Registries& registries,
               const InputLimits& limits) {
  const auto& to_run = session.to_run();
  const auto threads = static_cast<std::size_t>(jobs > 0 ? jobs : 1);
  std::printf("Study '%s': %zu cases of %s on %d rank(s) of %zu thread(s)\n", session.study().name.c_str(),
              session.cases().size(), session.study().deck.c_str(), mpi.size(), threads);
  std::fflush(stdout);
  std::mutex lock;  // the counter and the session, shared by the workers and this thread
  std::size_t next = 0;
  // Every rank runs as many workers (the same --jobs): spares stop when no more cases are left.
  const std::size_t all_workers = threads * static_cast<std::size_t>(mpi.size());
  auto take = [&]() -> std::optional<std::size_t> {
    if (next < to_run.size() && interrupt_signal() == 0) return to_run[next++];
    return std::nullopt;
  };
  CaseSchedule schedule;
  schedule.next = [&] {
    const std::lock_guard<std::mutex> hold(lock);
    return take();
  };
  schedule.done = [&](std::size_t k, const CaseOutcome& o) {
    const std::lock_guard<std::mutex> hold(lock);
    session.record(k, o);
  };
  bool local_done = false;
  std::thread workers([&] {
    run_scheduled_cases(session.study(), session.cases(), threads, registries, limits, schedule);
    const std::lock_guard<std::mutex> hold(lock);
    local_done = true;
  });

  std::vector<bool> working(static_cast<std::size_t>(mpi.size()), true);
  int n_working = mpi.size() - 1;
  bool stop_sent = false;
  for (;;) {
    if (const int signal = interrupt_signal(); signal != 0 && !stop_sent) {
      for (int r = 1; r < mpi.size(); ++r)
        if (working[static_cast<std::size_t>(r)]) send_long(signal, r, stop);
      stop_sent = true;
    }
    MPI_Status st;
    if (probe(MPI_ANY_SOURCE, st)) {
      switch (st.MPI_TAG) {
        case need: {
          const long kind = receive_long(st);
          long answer = no_case_left;
          {
            const std::lock_guard<std::mutex> hold(lock);
            if (kind == spare && to_run.size() - next <= all_workers) answer = no_spare_now;
            else if (const auto k = take()) answer = static_cast<long>(*k);
          }
          send_long(answer, st.MPI_SOURCE, give_case);
          break;
        }
        case result: {
          const std::string text = receive_text(st);
          const std::size_t k = std::stoul(text);
          if (k >= session.cases().size()) break;  // not a case of this study: cannot come from trestle
          const std::string body = text.substr(text.find('\n') + 1);
          CaseOutcome o;
          if (text.find(" interrupted\n") < text.find('\n') + 1) {
            o.interrupted = true;
            o.message = body;
          } else if (const auto parsed = parse_case_outcome(body, session.study(), session.cases()[k].index, "")) {
            o = *parsed;
          } else {
            o.message = "rank " + std::to_string(st.MPI_SOURCE) + " sent an outcome that cannot be read";
          }
          const std::lock_guard<std::mutex> hold(lock);
          session.record(k, o);
          break;
        }
        case interrupt: request_interrupt(static_cast<int>(receive_long(st))); break;
        case done:
          receive_long(st);
          working[static_cast<std::size_t>(st.MPI_SOURCE)] = false;
          --n_working;
          send_long(0, st.MPI_SOURCE, bye);
          break;
        default: receive_long(st); break;
      }
      continue;
    }
    {
      const std::lock_guard<std::mutex> hold(lock);
      if (local_done && n_working == 0) break;
    }
    std::this_thread::sleep_for(coordinator_poll);
  }
  workers.join();
  return session.finish();
}

// A rank other than 0: its workers take cases from rank 0 through this thread.
int work(const StudySpec& study, const std::vector<StudyCase>& cases, int jobs, const Registries& registries,
         const InputLimits& limits) {
  const auto threads = static_cast<std::size_t>(jobs > 0 ? jobs : 1);
  std::mutex lock;
  std::condition_variable ready;   // a case came, or none is left: for the workers
  std::condition_variable wanted;  // a worker needs this thread: for this thread
  std::deque<long> given;          // cases rank 0 gave, not yet taken by a worker
  std::size_t waiting = 0;         // workers waiting for a case
  std::size_t asked = 0;           // NEEDs sent, not yet answered
  bool none_left = false;          // rank 0 answered no_case_left
  bool spares_refused = false;     // rank 0 answered no_spare_now: ask only for idle workers
  bool workers_done = false;
  std::deque<std::string> outbox;  // RESULT messages to send
  // What this rank holds or has asked for: a case for each waiting worker, and a spare each.
  auto short_of = [&]() -> std::size_t {
    if (none_left) return 0;
    const std::size_t want = waiting + (spares_refused ? 0 : threads), have = given.size() + asked;
    return want > have ? want - have : 0;
  };
  CaseSchedule schedule;
  schedule.next = [&]() -> std::optional<std::size_t> {
    std::unique_lock<std::mutex> hold(lock);
    ++waiting;
    wanted.notify_one();
    ready.wait(hold, [&] { return !given.empty() || none_left; });
    --waiting;
    if (given.empty()) return std::nullopt;
    const long k = given.front();
    given.pop_front();
    wanted.notify_one();  // a spare to replace
    return static_cast<std::size_t>(k);
  };
  schedule.done = [&](std::size_t k, const CaseOutcome& o) {
    const std::lock_guard<std::mutex> hold(lock);
    outbox.push_back(result_message(study, cases, k, o));
    wanted.notify_one();
  };
  // Without cases (this rank could not read them) it takes none, and says it is done at once.
  workers_done = cases.empty();
  std::thread workers([&] {
    if (cases.empty()) return;
    run_scheduled_cases(study, cases, threads, registries, limits, schedule);
    const std::lock_guard<std::mutex> hold(lock);
    workers_done = true;
    wanted.notify_one();
  });

  bool told = false;
  for (;;) {
    std::deque<std::string> results;
    std::vector<long> needs;  // the kind of each NEED to send
    bool finished = false;
    {
      const std::lock_guard<std::mutex> hold(lock);
      results.swap(outbox);
      for (std::size_t n = short_of(); n > 0; --n, ++asked)
        needs.push_back(given.size() + asked < waiting ? for_idle_worker : spare);
      finished = workers_done;
    }
    for (const std::string& r : results) send_text(r, 0, result);
    for (const long kind : needs) send_long(kind, 0, need);
    if (const int signal = interrupt_signal(); signal != 0 && !told) {
      send_long(signal, 0, interrupt);
      told = true;
    }
    if (finished && results.empty()) break;
    MPI_Status st;
    bool any = false;
    while (probe(0, st)) {
      any = true;
      const long v = receive_long(st);
      const std::lock_guard<std::mutex> hold(lock);
      if (st.MPI_TAG == give_case) {
        --asked;
        if (v >= 0) given.push_back(v);
        else if (v == no_spare_now) spares_refused = true;
        else none_left = true;
      } else if (st.MPI_TAG == stop && interrupt_signal() == 0) {
        request_interrupt(static_cast<int>(v));
      }
      ready.notify_all();
    }
    if (any || !results.empty() || !needs.empty()) continue;
    std::unique_lock<std::mutex> hold(lock);
    const bool starving = waiting > given.size() && asked > 0;  // an answer is awaited by an idle worker
    wanted.wait_for(hold, starving ? starving_poll : idle_poll,
                    [&] { return !outbox.empty() || short_of() > 0 || workers_done; });
  }
  workers.join();
  // Leave only when rank 0 says so: every message it sent this rank has then come.
  send_long(0, 0, done);
  for (MPI_Status st;;) {
    if (!probe(0, st)) {
      std::this_thread::sleep_for(starving_poll);
      continue;
    }
    const long v = receive_long(st);
    if (st.MPI_TAG == bye) break;
    if (st.MPI_TAG == stop && interrupt_signal() == 0) request_interrupt(static_cast<int>(v));
  }
  const int signal = interrupt_signal();
  return signal != 0 ? interrupted_exit_code(signal) : 0;
}

// What the other ranks need of rank 0's set-up: its exit status if it failed, else the case decks.
std::string describe_cases(const std::vector<StudyCase>& cases) {
  std::string text = "0\n";
  for (const StudyCase& c : cases) text += std::to_string(c.index) + " " + c.deck_path + "\n";
  return text;
}

std::vector<StudyCase> read_cases(const std::string& text) {
  std::vector<StudyCase> cases;
  std::size_t at = text.find('\n') + 1;
  while (at < text.size()) {
    const std::size_t end = text.find('\n', at), space = text.find(' ', at);
    StudyCase c;
    c.index = std::stoul(text.substr(at, space - at));
    c.deck_path = text.substr(space + 1, end - space - 1);
    cases.push_back(std::move(c));
    at = end + 1;
  }
  return cases;
}

std::string host_name() {
  char name[256] = "";
  if (gethostname(name, sizeof name - 1) != 0) return "?";
  return name;
}

}  // namespace

bool built_with_mpi() { return true; }

int run_study_on_ranks(const StudyOptions& options, const Registries& registries, const InputLimits& limits) {
  const MpiRuntime mpi;
  if (mpi.rank() == 0) {
    std::unique_ptr<StudySession> session;
    std::exception_ptr failure;
    try {
      session = std::make_unique<StudySession>(options, registries, limits);
    } catch (...) {
      failure = std::current_exception();
    }
    std::string text = failure ? std::to_string(exit_status_of(failure)) + "\n" : describe_cases(session->cases());
    broadcast_text(text);
    if (failure) std::rethrow_exception(failure);  // main() reports it; the other ranks exit with its status
    const InterruptibleSection interruptible;
    return coordinate(mpi, *session, options.jobs, registries, limits);
  }
  std::string text;
  broadcast_text(text);
  if (const int status = std::stoi(text); status != 0) return status;
  const InterruptibleSection interruptible;
  std::vector<StudyCase> cases = read_cases(text);
  StudySpec study;
  try {
    study = read_study(options.study_path, limits);
    if (!cases.empty() && !std::filesystem::exists(cases.front().deck_path))
      throw std::runtime_error("'" + cases.front().deck_path + "', written by rank 0, is not there: --out must be on a "
                               "file system every rank sees");
  } catch (const std::exception& e) {
    // This rank takes no case; the others run them all.
    std::fprintf(stderr, "trestle: rank %d on %s runs no case: %s\n", mpi.rank(), host_name().c_str(), e.what());
    cases.clear();
  }
  return work(study, cases, options.jobs, registries, limits);
}

}  // namespace trestle::app
