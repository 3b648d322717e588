#include "compare/csv_table.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "compare/errors.hpp"

namespace compare {

CsvTable CsvTable::read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw CompareError(path, "(file)", "a readable CSV file with a header row (not found or not readable)");
  CsvTable t;
  t.path_ = path;
  std::string line;
  if (!std::getline(in, line) || line.empty()) throw CompareError(path, "(header)", "a header row of column names");
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) t.names_.push_back(name);
  t.columns_.resize(t.names_.size());
  for (long number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    std::size_t c = 0, start = 0;
    while (start <= line.size()) {
      const std::size_t end = std::min(line.find(',', start), line.size());
      if (c >= t.names_.size())
        throw CompareError(path, "line " + std::to_string(number), std::to_string(t.names_.size()) + " values, got more");
      const std::string cell = line.substr(start, end - start);
      char* stop = nullptr;
      const double v = std::strtod(cell.c_str(), &stop);
      if (stop == cell.c_str() || *stop != '\0')  // strtod reads "nan" and "inf" as well
        throw CompareError(path, "line " + std::to_string(number) + ", column " + t.names_[c], "a number, got \"" + cell + "\"");
      t.columns_[c++].push_back(v);
      start = end + 1;
    }
    if (c != t.names_.size())
      throw CompareError(path, "line " + std::to_string(number), std::to_string(t.names_.size()) + " values, got " + std::to_string(c));
  }
  return t;
}

bool CsvTable::has(const std::string& name) const {
  for (const auto& n : names_)
    if (n == name) return true;
  return false;
}

const std::vector<Real>& CsvTable::column(const std::string& name) const {
  for (std::size_t c = 0; c < names_.size(); ++c)
    if (names_[c] == name) return columns_[c];
  std::string known;
  for (const auto& n : names_) known += (known.empty() ? "" : ", ") + n;
  throw CompareError(path_, name, "a column of the file (it has: " + known + ")");
}

}  // namespace compare
