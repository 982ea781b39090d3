#pragma once
// `cdpr study workspace` for app/'s registry.

#include <memory>

#include "studies/study.hpp"

namespace cdpr::studies {

std::unique_ptr<Study> make_workspace_study();

}  // namespace cdpr::studies
