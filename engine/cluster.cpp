#include "engine/cluster.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <stdexcept>

namespace cdpr::engine {

std::vector<std::size_t> Cluster::owned(std::size_t count) const {
  std::vector<std::size_t> items;
  for (std::size_t i = static_cast<std::size_t>(rank()); i < count; i += static_cast<std::size_t>(size())) items.push_back(i);
  return items;
}

std::string Cluster::describe() const { return fmt::format("rank {} of {}", rank(), size()); }

namespace {

class SingleProcess final : public Cluster {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  int local_size() const override { return 1; }
  std::vector<std::string> all_gather(const std::vector<std::string>& mine, std::size_t count,
                                      const std::string& what) const override {
    if (mine.size() != count) {
      throw std::logic_error(fmt::format("{}: {} items of {} given to a single process", what, mine.size(), count));
    }
    return mine;
  }
  void barrier(const std::string&) const override {}
  [[noreturn]] void abort(const std::string& why, int code) const override {
    std::cerr << "cdpr: " << why << '\n';
    std::exit(code);
  }
};

}  // namespace

std::shared_ptr<const Cluster> single_process() {
  static const std::shared_ptr<const Cluster> one = std::make_shared<SingleProcess>();
  return one;
}

bool started_by_launcher() {
  for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE", "MPI_LOCALNRANKS"}) {
    if (std::getenv(variable) != nullptr) return true;
  }
  return false;
}

int launcher_ranks() {
  for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "SLURM_STEP_NUM_TASKS"}) {
    if (const char* value = std::getenv(variable)) return std::max(1, std::atoi(value));
  }
  return 1;
}

#ifndef CDPR_WITH_MPI
bool built_with_mpi() { return false; }
std::shared_ptr<const Cluster> job_cluster(double) { return single_process(); }
#endif

}  // namespace cdpr::engine
