#include "analyze/lattice_lines.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace noisegen::analyze {
namespace {

struct Differences {
  std::vector<double> all;
  double latticeSum = 0;
  int latticeCount = 0;
};

bool straddles(double origin, double scale, int index) {
  return std::floor(origin + index * scale) != std::floor(origin + (index + 1) * scale);
}

// D for the pairs (line, line + 1) along one direction, each averaged over
// `length` values; `at(line, k)` reads the k-th value of a line.
template <typename At>
void addDifferences(Differences& d, int lines, int length, double origin, double scale, At at) {
  for (int line = 0; line + 1 < lines; ++line) {
    double sum = 0;
    for (int k = 0; k < length; ++k) sum += std::abs(double(at(line + 1, k)) - at(line, k));
    const double mean = sum / length;
    d.all.push_back(mean);
    if (straddles(origin, scale, line)) {
      d.latticeSum += mean;
      ++d.latticeCount;
    }
  }
}

// C for the stencils (line - 1, line, line + 1), likewise.
template <typename At>
void addCreases(Differences& d, int lines, int length, double origin, double scale, At at) {
  for (int line = 1; line + 1 < lines; ++line) {
    double sum = 0;
    for (int k = 0; k < length; ++k)
      sum += std::abs(double(at(line + 1, k)) - 2.0 * at(line, k) + at(line - 1, k));
    const double mean = sum / length;
    d.all.push_back(mean);
    // A lattice line strictly between the stencil's outer samples.
    const double first = origin + (line - 1) * scale, last = origin + (line + 1) * scale;
    if (std::floor(first) + 1 < last) {
      d.latticeSum += mean;
      ++d.latticeCount;
    }
  }
}

std::optional<double> ratioToMean(const Differences& d) {
  if (d.latticeCount == 0 || d.all.empty()) return std::nullopt;
  double sum = 0;
  for (double v : d.all) sum += v;
  if (!(sum > 0)) return std::nullopt;
  return d.latticeSum / d.latticeCount / (sum / double(d.all.size()));
}

std::optional<double> ratioToMedian(Differences& d) {
  if (d.latticeCount == 0 || d.all.empty()) return std::nullopt;
  auto middle = d.all.begin() + std::ptrdiff_t(d.all.size() / 2);
  std::nth_element(d.all.begin(), middle, d.all.end());
  if (!(*middle > 0)) return std::nullopt;
  return d.latticeSum / d.latticeCount / *middle;
}

}  // namespace

LatticeLines latticeLines(std::span<const Field> fields) {
  Differences rows, columns, creaseRows, creaseColumns;
  for (const Field& f : fields) {
    const auto value = [&](int x, int y) {
      return f.values[std::size_t(y) * std::size_t(f.width) + std::size_t(x)];
    };
    const auto inRow = [&](int row, int x) { return value(x, row); };
    const auto inColumn = [&](int column, int y) { return value(column, y); };
    if (!f.rowsOnly) {
      addDifferences(rows, f.height, f.width, f.originY, f.scale, inRow);
      addCreases(creaseRows, f.height, f.width, f.originY, f.scale, inRow);
    }
    addDifferences(columns, f.width, f.height, f.originX, f.scale, inColumn);
    addCreases(creaseColumns, f.width, f.height, f.originX, f.scale, inColumn);
  }
  return {ratioToMedian(rows), ratioToMedian(columns), ratioToMean(creaseRows),
          ratioToMean(creaseColumns)};
}

}  // namespace noisegen::analyze
