#pragma once
// Range checks for numeric options whose failures read as plain words
// ("--threads: -1 must be >= 0"); CLI11's own NonNegativeNumber prints its
// bound, DBL_MAX, with 310 digits.
#include <CLI/CLI.hpp>

namespace unpile::cli {

CLI::Validator nonNegative();                     // >= 0
CLI::Validator positive();                        // > 0
CLI::Validator between(double low, double high);  // low <= value <= high
CLI::Validator seedValue();                       // 0 to 2^64 - 1, no sign: CLI11 would wrap "-1"

}  // namespace unpile::cli
