#include "studies/study.hpp"

namespace cdpr::studies {

StudyOption StudyOption::above(std::string flag, std::string help, Target target, double low,
                               double high) {
  StudyOption option{std::move(flag), std::move(help), target, {}};
  option.min = low;
  option.max = high;
  option.exclusive_min = true;
  return option;
}

StudyOption StudyOption::within(std::string flag, std::string help, Target target, double low,
                                double high) {
  StudyOption option{std::move(flag), std::move(help), target, {}};
  option.min = low;
  option.max = high;
  return option;
}

StudyOption StudyOption::parsed(std::string flag, std::string help, Setter set, std::string default_text) {
  StudyOption option{std::move(flag), std::move(help), std::move(set), {}};
  option.default_text = std::move(default_text);
  return option;
}

StudyOption StudyOption::plain(std::string flag, std::string help, Target target) {
  return StudyOption{std::move(flag), std::move(help), target, {}};
}

}  // namespace cdpr::studies
