#pragma once
// `cdpr study sag` (studies/sag/sag_study.hpp).

#include <memory>

#include "studies/study.hpp"

namespace cdpr::studies {

std::unique_ptr<Study> make_sag_study();

}  // namespace cdpr::studies
