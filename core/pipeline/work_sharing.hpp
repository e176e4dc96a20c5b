#pragma once
// How the items of a long run (the frame-sets of `mvreid fuse`, the images of `mvreid detect`)
// are shared among the processes of one job: done here, one after the other (LocalWorkSharing),
// or handed out among the ranks of an MPI job (app/cli/mpi_work_sharing). Items travel as
// bytes, so the core never knows how they cross between processes.

#include <atomic>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace mvreid {

class WorkSharing {
public:
  virtual ~WorkSharing() = default;

  // This process's rank and the ranks of the job (0 and 1 for a process of its own). Rank 0
  // gathers the results and writes the outputs.
  virtual int rank() const = 0;
  virtual int ranks() const = 0;

  // Runs work(i) once for every i < count and on rank 0 gives done(i, bytes) each result as
  // it arrives (in any order). Items are handed out on request, so a rank that finishes early
  // takes the next; with `pinned` (count entries) item i runs on rank pinned[i], e.g. where
  // the data of an earlier share already is. Returns the rank that ran each item (on rank 0;
  // -1 elsewhere), or nothing when `cancel` was set (rank 0 stops handing out). An item whose work throws fails the
  // share on rank 0 with an Error naming the rank and itemName(i), and the reason.
  // Every rank calls share with the same count; done and itemName are used on rank 0 only.
  using Work = std::function<std::string(std::size_t)>;
  using Done = std::function<void(std::size_t, std::string&&)>;
  using ItemName = std::function<std::string(std::size_t)>;
  virtual std::optional<std::vector<int>> share(std::size_t count, const Work& work, const Done& done, const ItemName& itemName,
                                 const std::atomic<bool>* cancel, const std::vector<int>& pinned = {}) = 0;

  // Rank 0's `bytes` on every rank.
  virtual std::string broadcast(const std::string& bytes) = 0;
};

// Everything in this process, in item order.
class LocalWorkSharing final : public WorkSharing {
public:
  int rank() const override { return 0; }
  int ranks() const override { return 1; }
  std::optional<std::vector<int>> share(std::size_t count, const Work& work, const Done& done, const ItemName& itemName,
                         const std::atomic<bool>* cancel, const std::vector<int>& pinned = {}) override;
  std::string broadcast(const std::string& bytes) override { return bytes; }
};

}  // namespace mvreid
