#include "studies/sharded_stages.hpp"

namespace cdpr::studies {

std::vector<std::size_t> owned_items(const StudyContext& ctx, std::size_t count) {
  return (ctx.cluster ? *ctx.cluster : *engine::single_process()).owned(count);
}

}  // namespace cdpr::studies
