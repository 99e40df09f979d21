#pragma once
// A table of points (one row a point) read from the formats the analysis tools accept:
// CSV (no header), NumPy .npy (float64/float32/int, C order, 2-D) or an HDF5 dataset
// named "file.h5:/name". Every problem is an InputError naming the file.
#include <cstdint>
#include <string>
#include <vector>

namespace o4a {

struct PointTable {
  std::int64_t rows = 0;
  int cols = 0;
  std::vector<double> values;  // rows × cols, row-major
  const double* row(std::int64_t i) const { return values.data() + i * cols; }
  double at(std::int64_t i, int j) const { return values[i * cols + j]; }
};

// Rejects ragged rows, NaN/Inf and empty tables.
PointTable ReadPointTable(const std::string& spec);
void WritePointTableCsv(const PointTable& table, const std::string& path);
void WritePointTableNpy(const PointTable& table, const std::string& path);

}  // namespace o4a
