#pragma once
// compare's errors, in the project's one form: error: <file>: <key>: <what was expected>.
#include <cstdio>
#include <stdexcept>
#include <string>

namespace compare {

struct CompareError : std::runtime_error {
  CompareError(const std::string& file, const std::string& key, const std::string& expected)
      : std::runtime_error("error: " + file + ": " + key + ": " + expected) {}
};

/// A number as messages print it (%g).
inline std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace compare
