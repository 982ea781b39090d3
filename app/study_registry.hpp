#pragma once
// Every study the command line offers, in --help order. Adding a study: write its Study
// (compute, write, options) in one file and add one line to study_registry.cpp.

#include <memory>
#include <vector>

#include "studies/study.hpp"

namespace cdpr::app {

std::vector<std::unique_ptr<studies::Study>> registered_studies();

}  // namespace cdpr::app
