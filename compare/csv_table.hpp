#pragma once
// A numeric CSV file with a header row (the samples both methods write: surface.csv,
// sections.csv, probes.csv), read whole; columns by name. Errors name the file, the column and
// the line.
#include <string>
#include <vector>

#include "mps/types.hpp"

namespace compare {

using mps::Real;

class CsvTable {
 public:
  static CsvTable read(const std::string& path);
  const std::string& path() const { return path_; }
  std::size_t rows() const { return columns_.empty() ? 0 : columns_.front().size(); }
  bool has(const std::string& name) const;
  /// The column `name`; a CompareError naming the file and the column if it is not there.
  const std::vector<Real>& column(const std::string& name) const;

 private:
  std::string path_;
  std::vector<std::string> names_;
  std::vector<std::vector<Real>> columns_;
};

}  // namespace compare
