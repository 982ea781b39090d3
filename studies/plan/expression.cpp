#include "studies/plan/expression.hpp"

#include <muParser.h>

#include <algorithm>
#include <stdexcept>

namespace cdpr::studies {

std::string expression_variable(const std::string& value_name) {
  std::string out;
  for (char c : value_name) {
    if (c == '[') out += '_';
    else if (c != ']') out += c;
  }
  return out;
}

Expression::Expression(const std::string& text, const std::vector<std::string>& variables)
    : parser_(std::make_unique<mu::Parser>()), storage_(variables.size(), 0.0) {
  try {
    for (std::size_t i = 0; i < variables.size(); ++i) parser_->DefineVar(variables[i], &storage_[i]);
    parser_->SetExpr(text);
    for (const auto& [name, pointer] : parser_->GetUsedVar()) {
      (void)pointer;
      used_.push_back(name);
    }
    parser_->Eval();  // a syntax error shows here, before any run
  } catch (const mu::Parser::exception_type& e) {
    throw std::invalid_argument("expression \"" + text + "\": " + e.GetMsg());
  }
}

Expression::~Expression() = default;
Expression::Expression(Expression&&) noexcept = default;
Expression& Expression::operator=(Expression&&) noexcept = default;

double Expression::evaluate(const std::vector<double>& values) {
  if (values.size() != storage_.size()) throw std::invalid_argument("expression: wrong number of values");
  std::copy(values.begin(), values.end(), storage_.begin());
  try {
    return parser_->Eval();
  } catch (const mu::Parser::exception_type& e) {
    throw std::invalid_argument("expression \"" + parser_->GetExpr() + "\": " + e.GetMsg());
  }
}

}  // namespace cdpr::studies
