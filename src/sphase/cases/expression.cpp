#include "sphase/cases/expression.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>

#include "sphase/core/error.hpp"
#include "sphase/core/text.hpp"

namespace sphase::cases {

namespace {

enum Code : std::uint8_t {
  kConst,
  kVar,
  // binary
  kAdd,
  kSub,
  kMul,
  kDiv,
  kPow,
  kMin,
  kMax,
  kAtan2,
  // unary
  kNeg,
  kSin,
  kCos,
  kTan,
  kAsin,
  kAcos,
  kAtan,
  kSinh,
  kCosh,
  kTanh,
  kExp,
  kLog,
  kLog10,
  kSqrt,
  kAbs,
  kFloor,
  kCeil,
  kErf,
  kErfc,
};

bool is_binary(std::uint8_t c) { return c >= kAdd && c <= kAtan2; }
bool is_unary(std::uint8_t c) { return c >= kNeg; }

double apply2(std::uint8_t c, double a, double b) {
  switch (c) {
    case kAdd: return a + b;
    case kSub: return a - b;
    case kMul: return a * b;
    case kDiv: return a / b;
    case kPow: return std::pow(a, b);
    case kMin: return std::fmin(a, b);
    case kMax: return std::fmax(a, b);
    case kAtan2: return std::atan2(a, b);
    default: return std::nan("");
  }
}

double apply1(std::uint8_t c, double a) {
  switch (c) {
    case kNeg: return -a;
    case kSin: return std::sin(a);
    case kCos: return std::cos(a);
    case kTan: return std::tan(a);
    case kAsin: return std::asin(a);
    case kAcos: return std::acos(a);
    case kAtan: return std::atan(a);
    case kSinh: return std::sinh(a);
    case kCosh: return std::cosh(a);
    case kTanh: return std::tanh(a);
    case kExp: return std::exp(a);
    case kLog: return std::log(a);
    case kLog10: return std::log10(a);
    case kSqrt: return std::sqrt(a);
    case kAbs: return std::fabs(a);
    case kFloor: return std::floor(a);
    case kCeil: return std::ceil(a);
    case kErf: return std::erf(a);
    case kErfc: return std::erfc(a);
    default: return std::nan("");
  }
}

struct Function {
  std::string_view name;
  int arity;
  std::uint8_t code;
};

constexpr Function kFunctions[] = {
    {"sin", 1, kSin},     {"cos", 1, kCos},   {"tan", 1, kTan},     {"asin", 1, kAsin},
    {"acos", 1, kAcos},   {"atan", 1, kAtan}, {"sinh", 1, kSinh},   {"cosh", 1, kCosh},
    {"tanh", 1, kTanh},   {"exp", 1, kExp},   {"log", 1, kLog},     {"log10", 1, kLog10},
    {"sqrt", 1, kSqrt},   {"abs", 1, kAbs},   {"floor", 1, kFloor}, {"ceil", 1, kCeil},
    {"erf", 1, kErf},     {"erfc", 1, kErfc},
    {"min", 2, kMin},     {"max", 2, kMax},   {"pow", 2, kPow},     {"atan2", 2, kAtan2},
};

const Function* find_function(std::string_view name) {
  for (const auto& f : kFunctions)
    if (f.name == name) return &f;
  return nullptr;
}

bool find_constant(std::string_view name, double& value) {
  if (name == "pi") {
    value = std::numbers::pi;
    return true;
  }
  if (name == "e") {
    value = std::numbers::e;
    return true;
  }
  return false;
}

std::string function_list() {
  std::string out;
  for (const auto& f : kFunctions) {
    if (!out.empty()) out += ", ";
    out += f.name;
  }
  return out;
}

bool is_name_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_name_char(char c) { return is_name_start(c) || (c >= '0' && c <= '9'); }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

class Parser {
 public:
  Parser(std::string_view text, const std::vector<std::string>& variables, std::vector<Expression::Op>& out)
      : s_(text), vars_(variables), out_(out) {}

  void run() {
    skip_ws();
    if (pos_ >= s_.size()) fail("the expression is empty; write a formula such as 1 - 0.15*sin(2*pi*x)");
    parse_sum();
    skip_ws();
    if (pos_ < s_.size()) {
      if (s_[pos_] == ')')
        fail("unbalanced parenthesis: ')' at column " + col(pos_) + " has no matching '('");
      if (s_[pos_] == ',')
        fail("unexpected ',' at column " + col(pos_) + "; commas only separate the arguments of a function");
      fail("unexpected " + token_at(pos_) + " at column " + col(pos_) +
           "; expected an operator (+ - * / ^) or the end of the expression");
    }
  }

 private:
  std::string_view s_;
  const std::vector<std::string>& vars_;
  std::vector<Expression::Op>& out_;
  std::size_t pos_ = 0;
  int depth_ = 0;

  static constexpr int kMaxDepth = 200;

  [[noreturn]] void fail(const std::string& why) const {
    throw Error("expression '" + excerpt(s_) + "': " + why);
  }
  static std::string col(std::size_t p) { return std::to_string(p + 1); }

  // 'text' (built by appending: GCC 12 warns falsely (-Wrestrict) on "'" + std::string).
  static std::string quoted(std::string_view text) {
    std::string out(1, '\'');
    out.append(excerpt(text, 40));
    out.push_back('\'');
    return out;
  }

  std::string token_at(std::size_t p) const {
    if (p >= s_.size()) return "end";
    if (is_name_char(s_[p])) {
      std::size_t e = p;
      while (e < s_.size() && is_name_char(s_[e])) ++e;
      return quoted(s_.substr(p, e - p));
    }
    return quoted(s_.substr(p, 1));
  }

  void skip_ws() {
    while (pos_ < s_.size() && (s_[pos_] == ' ' || s_[pos_] == '\t' || s_[pos_] == '\n' || s_[pos_] == '\r'))
      ++pos_;
  }
  bool accept(char c) {
    skip_ws();
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }

  void enter() {
    if (++depth_ > kMaxDepth) fail("the expression is nested too deeply");
  }
  void leave() { --depth_; }

  void emit(std::uint8_t code, double value = 0.0, std::uint32_t index = 0) {
    // Constant folding.
    const std::size_t n = out_.size();
    if (is_unary(code) && n >= 1 && out_[n - 1].code == kConst) {
      out_[n - 1].value = apply1(code, out_[n - 1].value);
      return;
    }
    if (is_binary(code) && n >= 2 && out_[n - 1].code == kConst && out_[n - 2].code == kConst) {
      out_[n - 2].value = apply2(code, out_[n - 2].value, out_[n - 1].value);
      out_.pop_back();
      return;
    }
    Expression::Op op;
    op.code = code;
    op.value = value;
    op.index = index;
    out_.push_back(op);
  }

  void parse_sum() {
    parse_product();
    for (;;) {
      if (accept('+')) {
        parse_product();
        emit(kAdd);
      } else if (accept('-')) {
        parse_product();
        emit(kSub);
      } else {
        return;
      }
    }
  }

  void parse_product() {
    parse_unary();
    for (;;) {
      if (accept('*')) {
        parse_unary();
        emit(kMul);
      } else if (accept('/')) {
        parse_unary();
        emit(kDiv);
      } else {
        return;
      }
    }
  }

  void parse_unary() {
    enter();
    if (accept('-')) {
      parse_unary();
      emit(kNeg);
    } else if (accept('+')) {
      parse_unary();
    } else {
      parse_power();
    }
    leave();
  }

  void parse_power() {
    parse_primary();
    if (accept('^')) {
      parse_unary();  // right-associative; allows 2^-x
      emit(kPow);
    }
  }

  void parse_primary() {
    skip_ws();
    if (pos_ >= s_.size()) fail("the expression ends where a number, a name or '(' was expected");
    const char c = s_[pos_];
    const std::size_t start = pos_;
    if (is_digit(c) || (c == '.' && pos_ + 1 < s_.size() && is_digit(s_[pos_ + 1]))) {
      parse_number();
      return;
    }
    if (c == '(') {
      ++pos_;
      enter();
      parse_sum();
      leave();
      if (!accept(')')) {
        skip_ws();
        if (pos_ >= s_.size())
          fail("unbalanced parenthesis: '(' at column " + col(start) + " is never closed");
        fail("expected ')' at column " + col(pos_) + " to close the '(' at column " + col(start) + ", found " +
             token_at(pos_));
      }
      return;
    }
    if (is_name_start(c)) {
      while (pos_ < s_.size() && is_name_char(s_[pos_])) ++pos_;
      std::string_view name = s_.substr(start, pos_ - start);
      std::size_t after = pos_;
      skip_ws();
      const bool call = pos_ < s_.size() && s_[pos_] == '(';
      pos_ = after;
      if (call) {
        parse_call(name, start);
        return;
      }
      if (auto it = std::find(vars_.begin(), vars_.end(), name); it != vars_.end()) {
        emit(kVar, 0.0, static_cast<std::uint32_t>(it - vars_.begin()));
        return;
      }
      double value = 0;
      if (find_constant(name, value)) {
        emit(kConst, value);
        return;
      }
      if (find_function(name))
        fail("function '" + std::string(name) + "' at column " + col(start) + " needs its argument in parentheses, as in " +
             std::string(name) + "(x)");
      std::string msg = "unknown name '" + std::string(name) + "' at column " + col(start) + "; ";
      if (vars_.empty()) {
        msg += "no variables are allowed here";
      } else {
        msg += "allowed variables: ";
        for (std::size_t i = 0; i < vars_.size(); ++i) msg += (i ? ", " : "") + vars_[i];
      }
      msg += " (constants: pi, e)";
      fail(msg);
    }
    if (c == ')') fail("unbalanced parenthesis: ')' at column " + col(pos_) + " has no matching '(' or closes an empty group");
    fail("expected a number, a name or '(' at column " + col(pos_) + ", found " + token_at(pos_));
  }

  void parse_call(std::string_view name, std::size_t start) {
    const Function* f = find_function(name);
    if (!f) {
      if (std::find(vars_.begin(), vars_.end(), name) != vars_.end() || name == "pi" || name == "e")
        fail(quoted(name) + " at column " + col(start) +
             " is not a function; write '*' to multiply, as in " + std::string(name) + "*(...)");
      fail("unknown function '" + std::string(name) + "' at column " + col(start) + "; functions: " + function_list());
    }
    skip_ws();
    const std::size_t open = pos_;
    ++pos_;  // '('
    enter();
    int args = 0;
    skip_ws();
    if (!(pos_ < s_.size() && s_[pos_] == ')')) {
      for (;;) {
        parse_sum();
        ++args;
        if (accept(',')) continue;
        if (accept(')')) break;
        skip_ws();
        if (pos_ >= s_.size())
          fail("unbalanced parenthesis: '(' at column " + col(open) + " is never closed");
        fail("expected ',' or ')' at column " + col(pos_) + " in the arguments of " + std::string(name) +
             ", found " + token_at(pos_));
      }
    } else {
      ++pos_;
    }
    leave();
    if (args != f->arity)
      fail("function '" + std::string(name) + "' at column " + col(start) + " takes " + std::to_string(f->arity) +
           (f->arity == 1 ? " argument" : " arguments") + ", got " + std::to_string(args));
    emit(f->code);
  }

  void parse_number() {
    const std::size_t start = pos_;
    while (pos_ < s_.size() && is_digit(s_[pos_])) ++pos_;
    if (pos_ < s_.size() && s_[pos_] == '.') {
      ++pos_;
      while (pos_ < s_.size() && is_digit(s_[pos_])) ++pos_;
    }
    if (pos_ < s_.size() && (s_[pos_] == 'e' || s_[pos_] == 'E')) {
      std::size_t p = pos_ + 1;
      if (p < s_.size() && (s_[p] == '+' || s_[p] == '-')) ++p;
      if (p < s_.size() && is_digit(s_[p])) {
        while (p < s_.size() && is_digit(s_[p])) ++p;
        pos_ = p;
      } else {
        fail("malformed number at column " + col(start) + ": the exponent after 'e' needs digits, as in 1e-3");
      }
    }
    double v = 0;
    auto res = std::from_chars(s_.data() + start, s_.data() + pos_, v);
    if (res.ec != std::errc() || res.ptr != s_.data() + pos_)
      fail("malformed or out-of-range number at column " + col(start));
    if (pos_ < s_.size() && (is_name_start(s_[pos_]) || s_[pos_] == '.'))
      fail("unexpected " + token_at(pos_) + " at column " + col(pos_) + " right after a number; write '*' to multiply");
    emit(kConst, v);
  }
};

}  // namespace

Expression Expression::parse(std::string_view text, std::vector<std::string> variables) {
  for (const auto& v : variables) {
    double dummy = 0;
    if (v.empty() || !is_name_start(v[0]) || !std::all_of(v.begin(), v.end(), is_name_char) ||
        find_function(v) || find_constant(v, dummy))
      throw Error("expression '" + excerpt(text) + "': invalid variable name '" + v + "' (internal error)");
  }
  Expression e;
  e.text_ = std::string(text);
  e.variables_ = std::move(variables);
  Parser(e.text_, e.variables_, e.program_).run();
  // Check the stack depth once, so evaluation can use a fixed-size stack.
  std::size_t depth = 0, deepest = 0;
  for (const Op& op : e.program_) {
    if (op.code == kConst || op.code == kVar)
      deepest = std::max(deepest, ++depth);
    else if (is_binary(op.code))
      --depth;
  }
  if (deepest > max_stack)
    throw Error("expression '" + excerpt(e.text_) + "': the expression is too complex (it needs an evaluation stack of " +
                std::to_string(deepest) + ", at most " + std::to_string(max_stack) + "); split or simplify it");
  return e;
}

bool Expression::is_constant() const noexcept {
  return std::none_of(program_.begin(), program_.end(), [](const Op& op) { return op.code == kVar; });
}

double Expression::operator()(std::span<const double> values) const {
  if (values.size() != variables_.size())
    throw Error("expression '" + excerpt(text_) + "' needs " + std::to_string(variables_.size()) + " values, got " +
                std::to_string(values.size()) + " (internal error)");
  double stack[max_stack];
  std::size_t sp = 0;
  for (const Op& op : program_) {
    switch (op.code) {
      case kConst: stack[sp++] = op.value; break;
      case kVar: stack[sp++] = values[op.index]; break;
      case kAdd: --sp; stack[sp - 1] += stack[sp]; break;
      case kSub: --sp; stack[sp - 1] -= stack[sp]; break;
      case kMul: --sp; stack[sp - 1] *= stack[sp]; break;
      case kDiv: --sp; stack[sp - 1] /= stack[sp]; break;
      case kPow: case kMin: case kMax: case kAtan2:
        --sp;
        stack[sp - 1] = apply2(op.code, stack[sp - 1], stack[sp]);
        break;
      default: stack[sp - 1] = apply1(op.code, stack[sp - 1]); break;
    }
  }
  return stack[0];
}

}  // namespace sphase::cases
