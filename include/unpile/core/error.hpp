#pragma once
// Bad user input is reported by throwing InputError; the CLI catches it once,
// prints what() as one line and exits with status 2. Physical outcomes (a pile
// that cannot be at rest, a search that finds no solution) are values, never errors.
// A long run stopped on request (SIGINT) throws Interrupted: neither a fault nor
// an outcome, so it derives from neither runtime_error nor InputError.
#include <exception>
#include <stdexcept>
#include <string>

namespace unpile {

class InputError : public std::runtime_error {
 public:
  // file, object id and field are named so that the message pinpoints the fault.
  InputError(const std::string& file, const std::string& object, const std::string& field,
             const std::string& problem)
      : std::runtime_error(format(file, object, field, problem)) {}

 private:
  static std::string format(const std::string& file, const std::string& object,
                            const std::string& field, const std::string& problem) {
    std::string s = file.empty() ? std::string("<input>") : file;
    if (!object.empty()) s += ": object '" + object + "'";
    if (!field.empty()) s += ": field '" + field + "'";
    return s + ": " + problem;
  }
};

class Interrupted : public std::exception {
 public:
  const char* what() const noexcept override { return "interrupted"; }
};

}  // namespace unpile
