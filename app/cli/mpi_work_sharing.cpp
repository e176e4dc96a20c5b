#include "cli/mpi_work_sharing.hpp"

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <iostream>
#include <thread>

#include "util/error.hpp"

#ifdef MVREID_HAVE_MPI
#define OMPI_SKIP_MPICXX 1  // the C interface only (Open MPI's mpi.h would bring its C++ bindings)
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace mvreid::cli {
namespace {

#ifdef MVREID_HAVE_MPI

// Whether a launcher started this process as a rank: Open MPI's mpirun, PMIx or PMI (srun).
bool launchedAsRank() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(name)) return true;
  return false;
}

enum Tag : int { kReady = 1, kResult = 2, kFailure = 3, kItem = 4 };

std::string withIndex(std::int64_t index, const std::string& text) {
  std::string out(sizeof index, '\0');
  std::memcpy(out.data(), &index, sizeof index);
  return out + text;
}

std::int64_t indexOf(const std::string& message) {
  std::int64_t index = -1;
  if (message.size() >= sizeof index) std::memcpy(&index, message.data(), sizeof index);
  return index;
}

// The test hook (see the header): the item that fails and how.
struct FailureHook {
  std::int64_t item = -1;  // -1: none
  bool abort = false;
};

FailureHook failureHook() {
  FailureHook hook;
  const char* text = std::getenv("MVREID_TEST_RANK_FAILS");
  long long item = -1;
  char how[16] = {};
  if (text && std::sscanf(text, "%lld:%15s", &item, how) == 2) {
    hook.item = item;
    hook.abort = std::strcmp(how, "abort") == 0;
  }
  return hook;
}

class MpiWorkSharing final : public WorkSharing {
public:
  MpiWorkSharing() {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &ranks_);
    hook_ = failureHook();
  }
  int rank() const override { return rank_; }
  int ranks() const override { return ranks_; }
  bool started() const { return started_; }

  std::optional<std::vector<int>> share(std::size_t count, const Work& work, const Done& done, const ItemName& itemName,
                                        const std::atomic<bool>* cancel, const std::vector<int>& pinned) override {
    started_ = true;
    if (rank_ == 0) return coordinate(count, done, itemName, cancel, pinned);
    serve(count, work);
    return std::vector<int>(count, -1);
  }

  std::string broadcast(const std::string& bytes) override {
    std::uint64_t size = bytes.size();
    MPI_Bcast(&size, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
    std::string out = rank_ == 0 ? bytes : std::string(size, '\0');
    MPI_Bcast(out.data(), static_cast<int>(size), MPI_BYTE, 0, MPI_COMM_WORLD);
    return out;
  }

private:
  // Rank 0: answers the workers until each has been told there is nothing left. It polls, so
  // Ctrl-C is seen while every worker is busy.
  std::optional<std::vector<int>> coordinate(std::size_t count, const Done& done, const ItemName& itemName,
                                             const std::atomic<bool>* cancel, const std::vector<int>& pinned) {
    std::vector<int> owner(count, -1);
    std::vector<std::deque<std::size_t>> queues(ranks_);
    if (!pinned.empty())
      for (std::size_t i = 0; i < count; ++i) queues.at(pinned.at(i)).push_back(i);
    std::size_t next = 0;
    int stopped = 0;
    const auto handOut = [&](int worker) {
      std::int64_t item = -1;
      if (pinned.empty()) {
        if (next < count) item = static_cast<std::int64_t>(next++);
      } else if (!queues[worker].empty()) {
        item = static_cast<std::int64_t>(queues[worker].front());
        queues[worker].pop_front();
      }
      if (item >= 0) owner[item] = worker;
      else ++stopped;
      MPI_Send(&item, 1, MPI_INT64_T, worker, kItem, MPI_COMM_WORLD);
    };
    while (stopped < ranks_ - 1) {
      if (cancel && cancel->load(std::memory_order_relaxed)) return std::nullopt;
      int pending = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &pending, &status);
      if (!pending) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        continue;
      }
      int size = 0;
      MPI_Get_count(&status, MPI_BYTE, &size);
      std::string message(static_cast<std::size_t>(size), '\0');
      MPI_Recv(message.data(), size, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      const int worker = status.MPI_SOURCE;
      const std::int64_t index = indexOf(message);
      const bool known = index >= 0 && static_cast<std::size_t>(index) < count;
      if (status.MPI_TAG == kFailure)
        throw Error("", "rank " + std::to_string(worker) + (known ? ", " + itemName(index) : std::string()), "",
                    message.substr(sizeof index));
      if (status.MPI_TAG == kResult && known) done(static_cast<std::size_t>(index), message.substr(sizeof index));
      handOut(worker);
    }
    return owner;
  }

  // Another rank: asks for items and sends back each result, until rank 0 says there are no more.
  // After a failure it waits for rank 0 to end the job.
  void serve(std::size_t count, const Work& work) {
    MPI_Send(nullptr, 0, MPI_BYTE, 0, kReady, MPI_COMM_WORLD);
    for (;;) {
      std::int64_t item = -1;
      MPI_Recv(&item, 1, MPI_INT64_T, 0, kItem, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (item < 0 || static_cast<std::size_t>(item) >= count) return;
      int tag = kResult;
      std::string reply;
      try {
        if (item == hook_.item) {
          if (hook_.abort) std::abort();
          throw Error("", "", "", "failed by MVREID_TEST_RANK_FAILS");
        }
        reply = withIndex(item, work(static_cast<std::size_t>(item)));
      } catch (const Cancelled&) {
        tag = kFailure;
        reply = withIndex(item, "cancelled");
      } catch (const std::exception& e) {
        tag = kFailure;
        reply = withIndex(item, e.what());
      }
      MPI_Send(reply.data(), static_cast<int>(reply.size()), MPI_BYTE, 0, tag, MPI_COMM_WORLD);
      if (tag == kFailure) {
        MPI_Recv(&item, 1, MPI_INT64_T, 0, kItem, MPI_COMM_WORLD, MPI_STATUS_IGNORE);  // ended by rank 0
        return;
      }
    }
  }

  int rank_ = 0, ranks_ = 1;
  bool started_ = false;
  FailureHook hook_;
};

MpiWorkSharing* gMpi = nullptr;

#endif

}  // namespace

void startWorkSharing(int& argc, char**& argv) {
#ifdef MVREID_HAVE_MPI
  if (!launchedAsRank()) return;
  int provided = 0;
  // Only the main thread calls MPI; detection's own threads never do.
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  static MpiWorkSharing mpi;
  gMpi = &mpi;
#else
  (void)argc;
  (void)argv;
#endif
}

WorkSharing& workSharing() {
#ifdef MVREID_HAVE_MPI
  if (gMpi) return *gMpi;
#endif
  static LocalWorkSharing local;
  return local;
}

int endWorkSharing(int code) {
#ifdef MVREID_HAVE_MPI
  if (!gMpi) return code;
  if (code != 0 && gMpi->started() && gMpi->ranks() > 1) {
    std::cerr << std::flush;
    MPI_Abort(MPI_COMM_WORLD, code);
  }
  MPI_Finalize();
#endif
  return code;
}

}  // namespace mvreid::cli
