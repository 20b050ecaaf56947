#pragma once
// A tiny math expression language for case-file geometry, e.g. height = "1 - 0.15*sin(2*pi*x)".
//
// Grammar: numbers (1, 2.5, .5, 1e-3), variables (names given by the program), constants pi and e,
// + - * / ^ (power, right-associative: 2^3^2 = 2^9; -2^2 = -4), unary minus and plus, parentheses,
// functions of one argument sin cos tan asin acos atan sinh cosh tanh exp log (natural) log10 sqrt
// abs floor ceil, and of two arguments min max pow atan2.
//
// The text is compiled once to a small stack program (constant sub-expressions folded);
// evaluation does not allocate.
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace sphase::cases {

class Expression {
 public:
  /// Compiles `text`; `variables` are the names it may use (e.g. {"x", "y", "z", "t"}).
  /// Throws sphase::Error naming the expression, the column and the reason, e.g.
  /// "expression '1 - 0.15*sin(2*pi*q)': unknown name 'q' at column 19; allowed variables: x, y".
  static Expression parse(std::string_view text, std::vector<std::string> variables);

  /// Evaluates with `values` in the order of `variables`; Error if the count differs.
  double operator()(std::span<const double> values) const;
  double operator()(std::initializer_list<double> values) const {
    return (*this)(std::span<const double>(values.begin(), values.size()));
  }

  const std::string& text() const noexcept { return text_; }
  const std::vector<std::string>& variables() const noexcept { return variables_; }
  /// True if the expression uses no variables (its value is then (*this)({...}) for any input).
  bool is_constant() const noexcept;

  /// Deepest evaluation stack an expression may need.
  static constexpr std::size_t max_stack = 64;

  struct Op {  // one instruction of the compiled program (internal)
    std::uint8_t code = 0;
    std::uint32_t index = 0;  // variable index for a load
    double value = 0.0;       // constant for a push
  };

 private:
  Expression() = default;
  std::string text_;
  std::vector<std::string> variables_;
  std::vector<Op> program_;
};

}  // namespace sphase::cases
