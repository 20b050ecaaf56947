#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "sphase/cases/expression.hpp"
#include "sphase/core/error.hpp"

using sphase::cases::Expression;

namespace {

double eval(const std::string& text, std::initializer_list<double> values = {},
            std::vector<std::string> vars = {}) {
  return Expression::parse(text, std::move(vars))(values);
}

std::string parse_error(const std::string& text, std::vector<std::string> vars = {"x", "y"}) {
  try {
    (void)Expression::parse(text, std::move(vars));
  } catch (const sphase::Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for '" << text << "'";
  return {};
}

}  // namespace

TEST(Expression, NumbersAndArithmetic) {
  EXPECT_DOUBLE_EQ(eval("1"), 1.0);
  EXPECT_DOUBLE_EQ(eval("2.5"), 2.5);
  EXPECT_DOUBLE_EQ(eval(".5"), 0.5);
  EXPECT_DOUBLE_EQ(eval("1e-3"), 0.001);
  EXPECT_DOUBLE_EQ(eval("2.5E+2"), 250.0);
  EXPECT_DOUBLE_EQ(eval("1 + 2 * 3"), 7.0);
  EXPECT_DOUBLE_EQ(eval("(1 + 2) * 3"), 9.0);
  EXPECT_DOUBLE_EQ(eval("10 - 4 - 3"), 3.0);   // left-assoc
  EXPECT_DOUBLE_EQ(eval("8 / 4 / 2"), 1.0);    // left-assoc
  EXPECT_DOUBLE_EQ(eval("2^3^2"), 512.0);      // right-assoc power
  EXPECT_DOUBLE_EQ(eval("-2^2"), -4.0);        // power binds tighter than unary minus
  EXPECT_DOUBLE_EQ(eval("2^-1"), 0.5);
  EXPECT_DOUBLE_EQ(eval("--3"), 3.0);
  EXPECT_DOUBLE_EQ(eval("+3 - -2"), 5.0);
  EXPECT_DOUBLE_EQ(eval("2*-3"), -6.0);
  EXPECT_DOUBLE_EQ(eval("  ( ( 4 ) )  "), 4.0);
}

TEST(Expression, ConstantsAndFunctions) {
  EXPECT_DOUBLE_EQ(eval("pi"), std::numbers::pi);
  EXPECT_DOUBLE_EQ(eval("e"), std::numbers::e);
  EXPECT_NEAR(eval("sin(pi/2)"), 1.0, 1e-15);
  EXPECT_NEAR(eval("cos(pi)"), -1.0, 1e-15);
  EXPECT_NEAR(eval("tan(pi/4)"), 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(eval("exp(0)"), 1.0);
  EXPECT_DOUBLE_EQ(eval("log(e)"), 1.0);
  EXPECT_DOUBLE_EQ(eval("sqrt(16)"), 4.0);
  EXPECT_DOUBLE_EQ(eval("abs(-3.5)"), 3.5);
  EXPECT_DOUBLE_EQ(eval("tanh(0)"), 0.0);
  EXPECT_DOUBLE_EQ(eval("erf(0.5)"), 0.5204998778130465);  // (Abramowitz & Stegun, table 7.1)
  EXPECT_NEAR(eval("erfc(0.5) + erf(0.5)"), 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(eval("min(3, -1)"), -1.0);
  EXPECT_DOUBLE_EQ(eval("max(3, -1)"), 3.0);
  EXPECT_DOUBLE_EQ(eval("pow(2, 10)"), 1024.0);
  EXPECT_DOUBLE_EQ(eval("max(min(1, 2), 0.5) + sqrt(abs(-9))"), 4.0);
}

TEST(Expression, Variables) {
  auto h = Expression::parse("1 - 0.15*sin(2*pi*x)", {"x", "y"});
  EXPECT_EQ(h.text(), "1 - 0.15*sin(2*pi*x)");
  EXPECT_FALSE(h.is_constant());
  EXPECT_NEAR(h({0.25, 7.0}), 0.85, 1e-15);
  EXPECT_NEAR(h({0.0, 7.0}), 1.0, 1e-15);
  std::array<double, 2> xy{0.75, 0.0};
  EXPECT_NEAR(h(xy), 1.15, 1e-15);

  auto f = Expression::parse("x*y + t^2 - z", {"x", "y", "z", "t"});
  EXPECT_DOUBLE_EQ(f({2, 3, 1, 4}), 2 * 3 + 16 - 1);
  EXPECT_TRUE(Expression::parse("2*pi", {"x"}).is_constant());
}

TEST(Expression, WrongNumberOfValuesThrows) {
  auto f = Expression::parse("x + y", {"x", "y"});
  EXPECT_THROW(f({1.0}), sphase::Error);
}

TEST(Expression, UnknownNameNamesColumnAndAllowedVariables) {
  std::string msg = parse_error("1 - 0.15*sin(2*pi*q)");
  EXPECT_NE(msg.find("expression '1 - 0.15*sin(2*pi*q)'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown name 'q' at column 19"), std::string::npos) << msg;
  EXPECT_NE(msg.find("allowed variables: x, y"), std::string::npos) << msg;
}

TEST(Expression, UnknownFunction) {
  std::string msg = parse_error("sine(x)");
  EXPECT_NE(msg.find("unknown function 'sine' at column 1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("sin, cos"), std::string::npos) << msg;
}

TEST(Expression, UnbalancedParentheses) {
  std::string msg = parse_error("(1 + x");
  EXPECT_NE(msg.find("unbalanced parenthesis"), std::string::npos) << msg;
  EXPECT_NE(msg.find("column 1"), std::string::npos) << msg;
  msg = parse_error("1 + x)");
  EXPECT_NE(msg.find("unbalanced parenthesis: ')' at column 6"), std::string::npos) << msg;
  msg = parse_error("sin(x");
  EXPECT_NE(msg.find("never closed"), std::string::npos) << msg;
}

TEST(Expression, TrailingGarbageAndOtherErrors) {
  std::string msg = parse_error("1 + 2 x");
  EXPECT_NE(msg.find("unexpected 'x' at column 7"), std::string::npos) << msg;
  EXPECT_NE(parse_error("2x").find("write '*' to multiply"), std::string::npos);
  EXPECT_NE(parse_error("").find("empty"), std::string::npos);
  EXPECT_NE(parse_error("1 +").find("ends where"), std::string::npos);
  EXPECT_NE(parse_error("1 $ 2").find("column 3"), std::string::npos);
  EXPECT_NE(parse_error("min(1)").find("takes 2 arguments, got 1"), std::string::npos);
  EXPECT_NE(parse_error("sin(1, 2)").find("takes 1 argument, got 2"), std::string::npos);
  EXPECT_NE(parse_error("sin").find("needs its argument in parentheses"), std::string::npos);
  EXPECT_NE(parse_error("x(2)").find("is not a function"), std::string::npos);
  EXPECT_NE(parse_error("1e").find("exponent"), std::string::npos);
  EXPECT_NE(parse_error("1, 2").find("unexpected ','"), std::string::npos);
  EXPECT_NE(parse_error("()").find("column 2"), std::string::npos);
  EXPECT_NE(parse_error("x", {}).find("no variables are allowed"), std::string::npos);
}

TEST(Expression, DeepNestingIsAnErrorNotACrash) {
  std::string deep(100000, '(');
  deep += "1";
  deep += std::string(100000, ')');
  EXPECT_THROW((void)Expression::parse(deep, {}), sphase::Error);
  std::string long_sum = "1";
  for (int i = 0; i < 1000; ++i) long_sum += " + x";
  EXPECT_DOUBLE_EQ(Expression::parse(long_sum, {"x"})({2.0}), 2001.0);
}
