#include "o4a/core/point_table.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "o4a/core/atomic_write.h"
#include "o4a/core/errors.h"
#include "o4a/core/hdf5_file.h"

namespace o4a {
namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

PointTable ReadCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open for reading");
  PointTable t;
  std::string line;
  std::int64_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    std::stringstream fields(line);
    std::string field;
    int cols = 0;
    while (std::getline(fields, field, ',')) {
      char* end = nullptr;
      const double v = std::strtod(field.c_str(), &end);
      while (end && (*end == ' ' || *end == '\t')) ++end;
      // The whole field, up to its size: a NUL byte inside would otherwise end it unseen.
      if (end == field.c_str() || end != field.c_str() + field.size())
        throw InputError(path, "line " + std::to_string(line_no),
                         "not a number: '" + field + "' (CSV of numbers, no header)");
      t.values.push_back(v);
      ++cols;
    }
    if (t.rows == 0) t.cols = cols;
    if (cols != t.cols)
      throw InputError(
          path, "line " + std::to_string(line_no),
          "has " + std::to_string(cols) + " columns, the first row has " + std::to_string(t.cols));
    ++t.rows;
  }
  return t;
}

// The .npy header is a Python dict literal: {'descr': '<f8', 'fortran_order': False, 'shape': (N, D), }
std::string HeaderValue(const std::string& header, const std::string& key, const std::string& path) {
  const auto k = header.find("'" + key + "'");
  if (k == std::string::npos) throw InputError(path, key, "missing in the .npy header");
  auto v = header.find(':', k);
  if (v == std::string::npos) throw InputError(path, key, "malformed .npy header");
  ++v;
  while (v < header.size() && header[v] == ' ') ++v;
  std::size_t end;
  if (header[v] == '(') {
    end = header.find(')', v);
    if (end == std::string::npos) throw InputError(path, key, "malformed .npy header");
    return header.substr(v, end - v + 1);
  }
  end = header.find_first_of(",}", v);
  return header.substr(v, end - v);
}

// The numbers of a shape tuple "(N, D)"; each below 2^53, so products of them stay exact in double.
std::vector<std::int64_t> ParseShape(const std::string& shape, const std::string& path) {
  std::vector<std::int64_t> dims;
  for (std::size_t i = 1; i < shape.size();) {
    if (!std::isdigit(static_cast<unsigned char>(shape[i]))) {
      ++i;
      continue;
    }
    std::int64_t d = 0;
    for (; i < shape.size() && std::isdigit(static_cast<unsigned char>(shape[i])); ++i) {
      d = d * 10 + (shape[i] - '0');
      if (d >= (std::int64_t{1} << 53)) throw InputError(path, "shape", "dimension too large in " + shape);
    }
    dims.push_back(d);
  }
  return dims;
}

PointTable ReadNpy(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw InputError(path, "", "cannot open for reading");
  const std::int64_t file_size = static_cast<std::int64_t>(in.tellg());
  in.seekg(0);
  char magic[8];
  if (!in.read(magic, 8) || std::memcmp(magic, "\x93NUMPY", 6) != 0)
    throw InputError(path, "", "not a NumPy .npy file (bad magic)");
  std::uint32_t header_len = 0;
  if (magic[6] == 1) {
    unsigned char b[2];
    in.read(reinterpret_cast<char*>(b), 2);
    header_len = b[0] | (b[1] << 8);
  } else {
    unsigned char b[4];
    in.read(reinterpret_cast<char*>(b), 4);
    header_len = b[0] | (b[1] << 8) | (b[2] << 16) | (static_cast<std::uint32_t>(b[3]) << 24);
  }
  // The lengths a header declares are checked against the file before anything is allocated.
  if (!in || header_len > file_size - in.tellg()) throw InputError(path, "", "truncated .npy header");
  std::string header(header_len, '\0');
  if (!in.read(header.data(), header_len)) throw InputError(path, "", "truncated .npy header");
  std::string descr = HeaderValue(header, "descr", path);
  descr.erase(std::remove(descr.begin(), descr.end(), '\''), descr.end());
  if (HeaderValue(header, "fortran_order", path).find("True") != std::string::npos)
    throw InputError(path, "fortran_order", "Fortran-ordered arrays are not supported; save C order");
  const std::string shape = HeaderValue(header, "shape", path);
  std::vector<std::int64_t> dims = ParseShape(shape, path);
  if (dims.size() == 1) dims.push_back(1);
  if (dims.size() != 2)
    throw InputError(path, "shape", "expected a 2-D array (points × coordinates), got " + shape);
  if (dims[1] > std::numeric_limits<int>::max())
    throw InputError(path, "shape", "more coordinates per point than o4a handles: " + shape);
  int size = 0;
  if (descr == "<f8" || descr == "<i8")
    size = 8;
  else if (descr == "<f4" || descr == "<i4")
    size = 4;
  else
    throw InputError(path, "descr",
                     "unsupported dtype '" + descr + "' (use float64, float32, int32 or int64)");
  const std::int64_t data_bytes = file_size - in.tellg();
  if (static_cast<double>(dims[0]) * static_cast<double>(dims[1]) * size > static_cast<double>(data_bytes))
    throw InputError(path, "",
                     "truncated: the header's shape " + shape + " needs more data than the file has");
  PointTable t;
  t.rows = dims[0];
  t.cols = static_cast<int>(dims[1]);
  const std::size_t count = static_cast<std::size_t>(t.rows) * t.cols;
  std::vector<char> raw(count * size);
  if (!in.read(raw.data(), static_cast<std::streamsize>(raw.size())))
    throw InputError(path, "", "truncated: the header promises " + std::to_string(count) + " values");
  t.values.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const char* p = raw.data() + i * size;
    if (descr == "<f8") {
      double v;
      std::memcpy(&v, p, 8);
      t.values[i] = v;
    } else if (descr == "<f4") {
      float v;
      std::memcpy(&v, p, 4);
      t.values[i] = v;
    } else if (descr == "<i8") {
      std::int64_t v;
      std::memcpy(&v, p, 8);
      t.values[i] = static_cast<double>(v);
    } else {
      std::int32_t v;
      std::memcpy(&v, p, 4);
      t.values[i] = v;
    }
  }
  return t;
}

PointTable ReadH5(const std::string& file, const std::string& dataset) {
  H5File h5 = H5File::OpenRead(file);
  if (!h5.Exists(dataset)) throw InputError(file, dataset, "no such dataset");
  std::vector<std::int64_t> dims;
  std::vector<double> values;
  try {
    values = h5.Read<double>(dataset, &dims);
  } catch (const InputError&) {
    std::vector<float> f = h5.Read<float>(dataset, &dims);
    values.assign(f.begin(), f.end());
  }
  if (dims.size() == 1) dims.push_back(1);
  if (dims.size() != 2) throw InputError(file, dataset, "expected a 2-D dataset (points × coordinates)");
  PointTable t;
  t.rows = dims[0];
  t.cols = static_cast<int>(dims[1]);
  t.values = std::move(values);
  return t;
}

}  // namespace

PointTable ReadPointTable(const std::string& spec) {
  PointTable t;
  const auto colon = spec.find(".h5:");
  if (colon != std::string::npos) {
    t = ReadH5(spec.substr(0, colon + 3), spec.substr(colon + 4));
  } else if (EndsWith(spec, ".npy")) {
    t = ReadNpy(spec);
  } else if (EndsWith(spec, ".csv") || EndsWith(spec, ".txt")) {
    t = ReadCsv(spec);
  } else {
    throw InputError(spec, "", "unknown point format: use .csv, .npy or file.h5:/dataset");
  }
  if (t.rows == 0 || t.cols == 0) throw InputError(spec, "", "contains no points");
  for (std::int64_t i = 0; i < t.rows; ++i)
    for (int j = 0; j < t.cols; ++j)
      if (!std::isfinite(t.at(i, j)))
        throw InputError(spec, "row " + std::to_string(i), "NaN or Inf in column " + std::to_string(j));
  return t;
}

// Writes through "<path>.partial", renamed when complete, so a crash leaves no half file.
template <typename Write>
void WriteAtomically(const std::string& path, std::ios::openmode mode, const Write& write) {
  std::ostringstream out(mode);
  write(out);
  WriteFileAtomically(path, out.str());
}

void WritePointTableCsv(const PointTable& table, const std::string& path) {
  WriteAtomically(path, std::ios::out, [&](std::ostream& out) {
    out.precision(10);
    for (std::int64_t i = 0; i < table.rows; ++i) {
      for (int j = 0; j < table.cols; ++j) out << (j ? "," : "") << table.at(i, j);
      out << "\n";
    }
  });
}

void WritePointTableNpy(const PointTable& table, const std::string& path) {
  std::string header = "{'descr': '<f8', 'fortran_order': False, 'shape': (" + std::to_string(table.rows) +
                       ", " + std::to_string(table.cols) + "), }";
  while ((10 + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  WriteAtomically(path, std::ios::binary, [&](std::ostream& out) {
    out.write("\x93NUMPY\x01\x00", 8);
    const unsigned char len[2] = {static_cast<unsigned char>(header.size() & 0xff),
                                  static_cast<unsigned char>(header.size() >> 8)};
    out.write(reinterpret_cast<const char*>(len), 2);
    out.write(header.data(), static_cast<std::streamsize>(header.size()));
    out.write(reinterpret_cast<const char*>(table.values.data()),
              static_cast<std::streamsize>(table.values.size() * sizeof(double)));
  });
}

}  // namespace o4a
