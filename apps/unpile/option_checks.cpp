#include "option_checks.hpp"

#include <cstdio>
#include <functional>
#include <string>

namespace unpile::cli {
namespace {

std::string show(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// `accepts` judges the value; `rule` completes "VALUE must be ...".
CLI::Validator numberCheck(std::function<bool(double)> accepts, const std::string& rule, const std::string& name) {
  return CLI::Validator(
      [accepts, rule](std::string& input) -> std::string {
        double value = 0.0;
        if (!CLI::detail::lexical_cast(input, value)) return "'" + input + "' is not a number";
        return accepts(value) ? std::string() : input + " must be " + rule;
      },
      name);
}

}  // namespace

CLI::Validator nonNegative() {
  return numberCheck([](double v) { return v >= 0.0; }, ">= 0", "NONNEGATIVE");
}

CLI::Validator positive() {
  return numberCheck([](double v) { return v > 0.0; }, "> 0", "POSITIVE");
}

CLI::Validator between(double low, double high) {
  return numberCheck([low, high](double v) { return v >= low && v <= high; },
                     "from " + show(low) + " to " + show(high), "[" + show(low) + ", " + show(high) + "]");
}

CLI::Validator seedValue() {
  return CLI::Validator(
      [](std::string& input) -> std::string {
        const bool digits = !input.empty() && input.find_first_not_of("0123456789") == std::string::npos;
        const bool fits = digits && (input.size() < 20 || (input.size() == 20 && input <= "18446744073709551615"));
        return fits ? std::string() : "'" + input + "' must be an integer from 0 to 18446744073709551615";
      },
      "SEED");
}

}  // namespace unpile::cli
