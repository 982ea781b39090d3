#pragma once
// The processes of one job: MPI ranks when `cdpr` is built with MPI and started by mpirun
// or srun, else a cluster of one. Work items are owned round-robin (item i by rank
// i mod size): a static shard, the same whatever the timing, so the results gathered in
// item order are the same bits for any rank count. Only the calling thread talks to the
// other ranks (TBB's workers never do).

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace cdpr::engine {

/// Longest wait at a collective for the other ranks, s, unless told otherwise.
constexpr double kDefaultRankTimeout = 3600.0;

class Cluster {
 public:
  virtual ~Cluster() = default;

  virtual int rank() const = 0;
  virtual int size() const = 0;
  /// Ranks on this machine (to share its cores between them).
  virtual int local_size() const = 0;

  /// Every rank's texts, those of the items it owns in item order, as one list of `count`
  /// texts in item order, on every rank. Collective: every rank calls it with the same
  /// `count` and `what` (named in a timeout's message).
  virtual std::vector<std::string> all_gather(const std::vector<std::string>& mine, std::size_t count,
                                              const std::string& what) const = 0;
  /// Returns once every rank has called it. Collective.
  virtual void barrier(const std::string& what) const = 0;
  /// Ends the whole job with `why` on stderr and exit code `code`.
  [[noreturn]] virtual void abort(const std::string& why, int code) const = 0;

  /// Time this rank spent in collectives (waiting for the others included), s, and bytes it
  /// received from them.
  virtual double collective_seconds() const { return 0.0; }
  virtual std::size_t gathered_bytes() const { return 0; }

  bool owns(std::size_t item) const { return static_cast<int>(item % static_cast<std::size_t>(size())) == rank(); }
  /// The items of `count` this rank owns, in order.
  std::vector<std::size_t> owned(std::size_t count) const;
  bool single() const { return size() == 1; }
  /// "rank 2 of 3".
  std::string describe() const;
};

/// The cluster of one process.
std::shared_ptr<const Cluster> single_process();

/// Whether this binary was built with MPI (CMake option CDPR_WITH_MPI).
bool built_with_mpi();

/// The job this process belongs to: initialises MPI when built with it and started by a
/// launcher (mpirun, mpiexec, srun: their environment variables), else single_process().
/// Collective waits longer than `timeout_seconds` end the job naming the rank and the wait.
/// MPI is finalised at exit.
std::shared_ptr<const Cluster> job_cluster(double timeout_seconds = kDefaultRankTimeout);

/// Whether the environment says an MPI launcher started this process.
bool started_by_launcher();
/// How many processes the launcher started, from its environment (1 without one).
int launcher_ranks();

}  // namespace cdpr::engine
