#include "studies/sharded_stages.hpp"

namespace cdpr::studies {

std::vector<std::size_t> owned_items(const StudyContext& ctx, std::size_t count) {
  return (ctx.cluster ? *ctx.cluster : *engine::single_process()).owned(count);
}

StudyContext share_work(const StudyContext& ctx, std::size_t count) {
  if (!ctx.cluster || ctx.cluster->single() || count >= static_cast<std::size_t>(ctx.cluster->size())) return ctx;
  StudyContext shared = ctx;
  shared.point_cluster = ctx.cluster;
  shared.cluster = nullptr;
  return shared;
}

}  // namespace cdpr::studies
