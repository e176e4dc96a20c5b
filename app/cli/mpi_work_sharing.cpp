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
#include "cli/mpi_abi.h"
#include "util/plugin_library.hpp"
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

// MPI, reached through the plugin libmvreid_mpi.so (cli/mpi_abi.h), loaded only in a rank.
struct Mpi {
  int (*abi)() = nullptr;
  int (*init)(int*, char***, int*, int*) = nullptr;
  int (*finalize)() = nullptr;
  int (*abort)(int) = nullptr;
  int (*sendBytes)(const void*, int, int, int) = nullptr;
  int (*recvBytes)(void*, int, int, int) = nullptr;
  int (*sendInt64)(long long, int, int) = nullptr;
  int (*recvInt64)(long long*, int, int) = nullptr;
  int (*probe)(int*, int*, int*, int*) = nullptr;
  int (*bcastUint64)(unsigned long long*, int) = nullptr;
  int (*bcastBytes)(void*, int, int) = nullptr;
};
Mpi gMpiCalls;

// The plugin's functions, or why it cannot be used.
std::string loadMpi() {
  const PluginLibrary lib = openPluginLibrary("the MPI plugin", "libmvreid_mpi.so", "MVREID_MPI_PLUGIN", MVREID_MPI_BUILD_DIR,
                                              /*global=*/true);
  if (!lib.problem.empty()) return lib.problem;
  Mpi& m = gMpiCalls;
  return pluginInterfaceProblem("the MPI plugin", lib,
                                bindPluginFunction(lib, "mvreid_mpi_abi", m.abi) &&
                                bindPluginFunction(lib, "mvreid_mpi_init", m.init) &&
                                bindPluginFunction(lib, "mvreid_mpi_finalize", m.finalize) &&
                                bindPluginFunction(lib, "mvreid_mpi_abort", m.abort) &&
                                bindPluginFunction(lib, "mvreid_mpi_send_bytes", m.sendBytes) &&
                                bindPluginFunction(lib, "mvreid_mpi_recv_bytes", m.recvBytes) &&
                                bindPluginFunction(lib, "mvreid_mpi_send_int64", m.sendInt64) &&
                                bindPluginFunction(lib, "mvreid_mpi_recv_int64", m.recvInt64) &&
                                bindPluginFunction(lib, "mvreid_mpi_probe", m.probe) &&
                                bindPluginFunction(lib, "mvreid_mpi_bcast_uint64", m.bcastUint64) &&
                                bindPluginFunction(lib, "mvreid_mpi_bcast_bytes", m.bcastBytes),
                                m.abi, MVREID_MPI_ABI);
}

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

class MpiWorkSharing final : public WorkSharing {
public:
  MpiWorkSharing(int rank, int ranks) : rank_(rank), ranks_(ranks) {}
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
    unsigned long long size = bytes.size();
    gMpiCalls.bcastUint64(&size, 0);
    std::string out = rank_ == 0 ? bytes : std::string(size, '\0');
    gMpiCalls.bcastBytes(out.data(), static_cast<int>(size), 0);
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
      gMpiCalls.sendInt64(item, worker, kItem);
    };
    while (stopped < ranks_ - 1) {
      if (cancel && cancel->load(std::memory_order_relaxed)) return std::nullopt;
      int pending = 0, worker = -1, tag = -1, size = 0;
      gMpiCalls.probe(&pending, &worker, &tag, &size);
      if (!pending) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        continue;
      }
      std::string message(static_cast<std::size_t>(size), '\0');
      gMpiCalls.recvBytes(message.data(), size, worker, tag);
      const std::int64_t index = indexOf(message);
      const bool known = index >= 0 && static_cast<std::size_t>(index) < count;
      if (tag == kFailure)
        throw Error("", "rank " + std::to_string(worker) + (known ? ", " + itemName(index) : std::string()), "",
                    message.substr(sizeof index));
      if (tag == kResult && known) done(static_cast<std::size_t>(index), message.substr(sizeof index));
      handOut(worker);
    }
    return owner;
  }

  // Another rank: asks for items and sends back each result, until rank 0 says there are no more.
  // After a failure it waits for rank 0 to end the job.
  void serve(std::size_t count, const Work& work) {
    gMpiCalls.sendBytes(nullptr, 0, 0, kReady);
    for (;;) {
      long long item = -1;
      gMpiCalls.recvInt64(&item, 0, kItem);
      if (item < 0 || static_cast<std::size_t>(item) >= count) return;
      int tag = kResult;
      std::string reply;
      try {
        reply = withIndex(item, work(static_cast<std::size_t>(item)));
      } catch (const Cancelled&) {
        tag = kFailure;
        reply = withIndex(item, "cancelled");
      } catch (const std::exception& e) {
        tag = kFailure;
        reply = withIndex(item, e.what());
      }
      gMpiCalls.sendBytes(reply.data(), static_cast<int>(reply.size()), 0, tag);
      if (tag == kFailure) {
        gMpiCalls.recvInt64(&item, 0, kItem);  // ended by rank 0
        return;
      }
    }
  }

  int rank_ = 0, ranks_ = 1;
  bool started_ = false;
};

MpiWorkSharing* gMpi = nullptr;

#endif

}  // namespace

void startWorkSharing(int& argc, char**& argv) {
#ifdef MVREID_HAVE_MPI
  if (!launchedAsRank()) return;
  // A rank that went on alone would redo the whole run and overwrite the others' file.
  if (const std::string problem = loadMpi(); !problem.empty()) {
    std::cerr << "mvreid: started as a rank of an MPI job, which needs " << problem << "\n";
    std::exit(1);
  }
  int rank = 0, ranks = 1;
  // Only the main thread calls MPI; detection's own threads never do.
  gMpiCalls.init(&argc, &argv, &rank, &ranks);
  static MpiWorkSharing mpi(rank, ranks);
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
    gMpiCalls.abort(code);
  }
  gMpiCalls.finalize();
#endif
  return code;
}

}  // namespace mvreid::cli
