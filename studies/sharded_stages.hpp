#pragma once
// A list of independent work items (the runs of a plan, their workspaces) spread over the
// ranks of ctx.cluster: each rank computes the items it owns (round-robin), each as its own
// checkpointed stage, then every rank receives every result in item order through the
// stage codec (engine/cache_codec.hpp). The codec writes doubles so that they read back to the same bits, so the
// results are those of one process, whatever the rank count.

#include <string>
#include <vector>

#include "engine/cluster.hpp"
#include "studies/study_context.hpp"

namespace cdpr::studies {

/// Every item's result on every rank, in item order, from `mine`: the results of the items
/// this rank owns, in order. Collective under MPI; `mine` itself without one.
template <typename Result>
std::vector<Result> gather_owned(const StudyContext& ctx, std::size_t count, const std::string& what,
                                 std::vector<Result> mine) {
  if (!ctx.cluster || ctx.cluster->single()) return mine;
  std::vector<std::string> texts;
  for (const Result& r : mine) texts.push_back(engine::cache_encode(r));
  const std::vector<std::string> all = ctx.cluster->all_gather(texts, count, what);
  std::vector<Result> out(count);
  for (std::size_t i = 0; i < count; ++i) engine::cache_decode(all[i], &out[i]);
  return out;
}

/// The context for `count` work items: with at least as many items as ranks, the items are
/// shared out (ctx.cluster); with fewer, every rank takes every item and the points of each
/// of its evaluations are shared out instead (ctx.point_cluster). Unchanged in one process.
StudyContext share_work(const StudyContext& ctx, std::size_t count);

/// The items of `count` this rank owns, in order (all of them without a cluster).
std::vector<std::size_t> owned_items(const StudyContext& ctx, std::size_t count);

/// compute(i) for every item i < count, on every rank. Result needs its stage-cache field
/// list, engine::CacheFields<Result> (its *_codec.hpp). Collective under MPI.
template <typename Result, typename Compute>
std::vector<Result> sharded(const StudyContext& ctx, std::size_t count, const std::string& what, Compute compute) {
  std::vector<Result> mine;
  for (std::size_t i : owned_items(ctx, count)) mine.push_back(compute(i));
  return gather_owned(ctx, count, what, std::move(mine));
}

}  // namespace cdpr::studies
