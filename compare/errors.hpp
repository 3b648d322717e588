#pragma once
// compare's errors, in the project's one form: error: <file>: <key>: <what was expected>.
#include <stdexcept>
#include <string>

namespace compare {

struct CompareError : std::runtime_error {
  CompareError(const std::string& file, const std::string& key, const std::string& expected)
      : std::runtime_error("error: " + file + ": " + key + ": " + expected) {}
};

}  // namespace compare
