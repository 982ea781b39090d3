// The MPI implementation of engine::Cluster (built with CDPR_WITH_MPI).
#include <mpi.h>

#include <fmt/format.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <thread>

#include "engine/cluster.hpp"
#include "engine/interruption.hpp"

namespace cdpr::engine {

namespace {

// One rank's texts packed for the wire: their count, each length, then the bytes.
std::vector<char> pack(const std::vector<std::string>& texts) {
  std::vector<std::uint64_t> header{texts.size()};
  std::size_t bytes = 0;
  for (const std::string& t : texts) {
    header.push_back(t.size());
    bytes += t.size();
  }
  std::vector<char> out(header.size() * sizeof(std::uint64_t) + bytes);
  std::memcpy(out.data(), header.data(), header.size() * sizeof(std::uint64_t));
  char* at = out.data() + header.size() * sizeof(std::uint64_t);
  for (const std::string& t : texts) {
    std::memcpy(at, t.data(), t.size());
    at += t.size();
  }
  return out;
}

std::vector<std::string> unpack(const char* data, std::size_t size, const std::string& what, int rank) {
  const auto bad = [&] { return std::runtime_error(fmt::format("{}: rank {} sent a malformed buffer", what, rank)); };
  std::uint64_t n = 0;
  if (size < sizeof n) throw bad();
  std::memcpy(&n, data, sizeof n);
  if (n > (size - sizeof n) / sizeof n) throw bad();
  std::vector<std::uint64_t> lengths(n);
  std::memcpy(lengths.data(), data + sizeof n, n * sizeof n);
  std::size_t at = (n + 1) * sizeof n;
  std::vector<std::string> texts;
  for (std::uint64_t length : lengths) {
    if (length > size - at) throw bad();
    texts.emplace_back(data + at, length);
    at += length;
  }
  return texts;
}

class MpiCluster final : public Cluster {
 public:
  explicit MpiCluster(double timeout_seconds) : timeout_seconds_(timeout_seconds) {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    MPI_Comm local;
    MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &local);
    MPI_Comm_size(local, &local_size_);
    MPI_Comm_free(&local);
  }

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  int local_size() const override { return local_size_; }
  double collective_seconds() const override { return collective_seconds_; }
  std::size_t gathered_bytes() const override { return gathered_bytes_; }

  std::vector<std::string> all_gather(const std::vector<std::string>& mine, std::size_t count,
                                      const std::string& what) const override {
    if (mine.size() != owned(count).size()) {
      throw std::logic_error(fmt::format("{}: {} holds {} items, owns {}", what, describe(), mine.size(), owned(count).size()));
    }
    const std::vector<char> sent = pack(mine);
    if (sent.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
      throw std::invalid_argument(fmt::format("{}: {} would send {} bytes, over MPI's 2 GiB per rank", what, describe(), sent.size()));
    }
    const int my_bytes = static_cast<int>(sent.size());
    std::vector<int> bytes(static_cast<std::size_t>(size_));
    MPI_Request request;
    MPI_Iallgather(&my_bytes, 1, MPI_INT, bytes.data(), 1, MPI_INT, MPI_COMM_WORLD, &request);
    wait(&request, what);
    std::vector<int> offsets(bytes.size(), 0);
    std::size_t total = 0;
    for (std::size_t r = 0; r < bytes.size(); ++r) {
      if (total > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
        throw std::invalid_argument(fmt::format("{}: the ranks' results exceed MPI's 2 GiB per gather", what));
      }
      offsets[r] = static_cast<int>(total);
      total += static_cast<std::size_t>(bytes[r]);
    }
    std::vector<char> received(total);
    MPI_Iallgatherv(sent.data(), my_bytes, MPI_CHAR, received.data(), bytes.data(), offsets.data(), MPI_CHAR,
                    MPI_COMM_WORLD, &request);
    wait(&request, what);
    gathered_bytes_ += total;
    return interleave(received, bytes, offsets, count, what);
  }

  void barrier(const std::string& what) const override {
    MPI_Request request;
    MPI_Ibarrier(MPI_COMM_WORLD, &request);
    wait(&request, what);
  }

  [[noreturn]] void abort(const std::string& why, int code) const override {
    std::cerr << "cdpr: " << describe() << ": " << why << std::endl;
    MPI_Abort(MPI_COMM_WORLD, code);
    std::exit(code);  // MPI_Abort does not return; this keeps the promise if it ever did
  }

 private:
  // Polls the collective so that a rank that never arrives ends the job instead of hanging
  // it, and so that Ctrl-C is seen while waiting.
  void wait(MPI_Request* request, const std::string& what) const {
    const auto start = std::chrono::steady_clock::now();
    for (int done = 0;;) {
      MPI_Test(request, &done, MPI_STATUS_IGNORE);
      const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (done) {
        collective_seconds_ += waited;
        return;
      }
      if (waited > timeout_seconds_) {
        abort(fmt::format("waited {:.0f} s at \"{}\" for the other ranks: one is stuck or failed (--rank-timeout)", waited,
                          what),
              3);
      }
      if (interrupt_requested()) abort(fmt::format("interrupted while waiting at \"{}\"", what), 130);
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }

  // Item i is rank (i mod size)'s (i div size)-th text.
  std::vector<std::string> interleave(const std::vector<char>& received, const std::vector<int>& bytes,
                                      const std::vector<int>& offsets, std::size_t count, const std::string& what) const {
    std::vector<std::vector<std::string>> per_rank;
    for (int r = 0; r < size_; ++r) {
      const auto k = static_cast<std::size_t>(r);
      per_rank.push_back(unpack(received.data() + offsets[k], static_cast<std::size_t>(bytes[k]), what, r));
    }
    std::vector<std::string> out(count);
    for (std::size_t i = 0; i < count; ++i) {
      const std::vector<std::string>& texts = per_rank[i % static_cast<std::size_t>(size_)];
      const std::size_t j = i / static_cast<std::size_t>(size_);
      if (j >= texts.size()) throw std::runtime_error(fmt::format("{}: rank {} sent too few items", what, i % size_));
      out[i] = texts[j];
    }
    return out;
  }

  int rank_ = 0, size_ = 1, local_size_ = 1;
  double timeout_seconds_;
  mutable double collective_seconds_ = 0.0;  // accounting only: the cluster's answers never depend on it
  mutable std::size_t gathered_bytes_ = 0;
};

void finalize_mpi() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}

}  // namespace

bool built_with_mpi() { return true; }

std::shared_ptr<const Cluster> job_cluster(double timeout_seconds) {
  if (!started_by_launcher()) return single_process();
  static std::shared_ptr<const Cluster> job;
  if (job) return job;
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    std::atexit(finalize_mpi);
  }
  job = std::make_shared<MpiCluster>(timeout_seconds);
  return job;
}

}  // namespace cdpr::engine
