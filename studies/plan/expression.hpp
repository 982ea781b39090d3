#pragma once
// A response computed from others: a formula over the factors and the plan's other values,
// parsed and evaluated by muParser (sin, cos, exp, log, sqrt, ^, min, max, ...).

#include <memory>
#include <string>
#include <vector>

namespace mu {
class Parser;
}  // namespace mu

namespace cdpr::studies {

/// The variable name of a value: "error[2]" is `error_2` in expressions.
std::string expression_variable(const std::string& value_name);

class Expression {
 public:
  /// Parses `text` over `variables` (in the order evaluate() takes their values).
  /// @throws std::invalid_argument with muParser's message (an unknown name, a syntax error).
  Expression(const std::string& text, const std::vector<std::string>& variables);
  ~Expression();
  Expression(Expression&&) noexcept;
  Expression& operator=(Expression&&) noexcept;

  /// The names the formula uses.
  const std::vector<std::string>& used() const { return used_; }
  /// The value at `values` (one per variable). @throws std::invalid_argument on a muParser error.
  double evaluate(const std::vector<double>& values);

 private:
  std::unique_ptr<mu::Parser> parser_;
  std::vector<double> storage_;
  std::vector<std::string> used_;
};

}  // namespace cdpr::studies
