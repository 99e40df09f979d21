#include "o4a/core/hdf5_file.h"

#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>

#include "hdf5_global_heap.h"
#include "o4a/core/errors.h"
#include "o4a/core/temp_files.h"

namespace o4a {

namespace {

// HDF5 prints its own error stacks by default; ours are InputErrors instead.
void SilenceHdf5() {
  static std::once_flag once;
  std::call_once(once, [] { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); });
}

enum TypeCode { kU8, kI8, kI32, kI64, kF32, kF64 };
template <typename T>
constexpr int CodeOf();
template <>
constexpr int CodeOf<std::uint8_t>() {
  return kU8;
}
template <>
constexpr int CodeOf<std::int8_t>() {
  return kI8;
}
template <>
constexpr int CodeOf<std::int32_t>() {
  return kI32;
}
template <>
constexpr int CodeOf<std::int64_t>() {
  return kI64;
}
template <>
constexpr int CodeOf<float>() {
  return kF32;
}
template <>
constexpr int CodeOf<double>() {
  return kF64;
}

hid_t NativeType(int code) {
  switch (code) {
    case kU8:
      return H5T_NATIVE_UINT8;
    case kI8:
      return H5T_NATIVE_INT8;
    case kI32:
      return H5T_NATIVE_INT32;
    case kI64:
      return H5T_NATIVE_INT64;
    case kF32:
      return H5T_NATIVE_FLOAT;
    default:
      return H5T_NATIVE_DOUBLE;
  }
}
bool IsFloat(int code) { return code == kF32 || code == kF64; }
const char* TypeName(int code) {
  static const char* kNames[] = {"uint8", "int8", "int32", "int64", "float32", "float64"};
  return kNames[code];
}

// Closes an HDF5 handle of any kind when it goes out of scope.
class Handle {
 public:
  explicit Handle(hid_t id) : id_(id) {}
  Handle(Handle&& other) noexcept : id_(other.id_) { other.id_ = -1; }
  Handle(const Handle&) = delete;
  ~Handle() {
    if (id_ >= 0) {
      switch (H5Iget_type(id_)) {
        case H5I_DATASET:
          H5Dclose(id_);
          break;
        case H5I_DATASPACE:
          H5Sclose(id_);
          break;
        case H5I_GROUP:
          H5Gclose(id_);
          break;
        case H5I_ATTR:
          H5Aclose(id_);
          break;
        case H5I_DATATYPE:
          H5Tclose(id_);
          break;
        case H5I_GENPROP_LST:
          H5Pclose(id_);
          break;
        default:
          break;
      }
    }
  }
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
};

void Check(herr_t status, const std::string& file, const std::string& object, const std::string& what) {
  if (status < 0) throw InputError(file, object, "HDF5 failed to " + what);
}

// Writing fails for the file system's reasons (full, read-only, gone), not the input's: IoError.
void CheckWrite(herr_t status, const std::string& file, const std::string& object, const std::string& what) {
  if (status < 0) throw IoError(file, object, "HDF5 failed to " + what);
}

std::vector<hsize_t> ToH(const std::vector<std::int64_t>& v) {
  return std::vector<hsize_t>(v.begin(), v.end());
}

Handle OpenDataset(hid_t file, const std::string& path, const std::string& name) {
  if (H5Lexists(file, name.c_str(), H5P_DEFAULT) <= 0) throw InputError(path, name, "missing dataset");
  Handle d(H5Dopen2(file, name.c_str(), H5P_DEFAULT));
  if (!d.ok()) throw InputError(path, name, "cannot open dataset (file truncated or corrupt?)");
  return d;
}

void CheckElementType(hid_t dset, int code, const std::string& path, const std::string& name) {
  Handle type(H5Dget_type(dset));
  const H5T_class_t cls = H5Tget_class(type.get());
  const bool want_float = IsFloat(code);
  if ((want_float && cls != H5T_FLOAT) || (!want_float && cls != H5T_INTEGER))
    throw InputError(path, name, std::string("wrong element type, expected ") + TypeName(code));
}

Handle OpenObject(hid_t file, const std::string& path, const std::string& object) {
  Handle o(H5Oopen(file, object.c_str(), H5P_DEFAULT));
  if (!o.ok()) throw InputError(path, object, "missing group or dataset");
  return o;
}

}  // namespace

H5File H5File::Create(const std::string& path) {
  SilenceHdf5();
  // The 1.10 file format checksums every piece of metadata (superblock, object headers, link and
  // attribute heaps, chunk indices), so HDF5 refuses a flipped byte there instead of parsing it;
  // the default, 1.0's, checksums none. h5py reads it with any HDF5 from 1.10 on.
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS));
  H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V110, H5F_LIBVER_V110);
  Handle fcpl(H5Pcreate(H5P_FILE_CREATE));
  H5Pset_obj_track_times(fcpl.get(), 0);  // the root group too: the same seed gives the same bytes
  const hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get());
  if (id < 0) throw IoError(path, "", "cannot create HDF5 file (directory missing or not writable?)");
  return H5File(path, id);
}

H5File H5File::OpenRead(const std::string& path) {
  SilenceHdf5();
  if (!std::ifstream(path).good()) throw InputError(path, "", "file not found or not readable");
  if (H5Fis_hdf5(path.c_str()) <= 0)
    throw InputError(path, "", "not a readable HDF5 file (missing, truncated or another format)");
  const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id < 0) throw InputError(path, "", "cannot open HDF5 file (truncated or corrupt?)");
  return H5File(path, id);
}

H5File::H5File(H5File&& other) noexcept : path_(std::move(other.path_)), id_(other.id_) { other.id_ = -1; }
H5File& H5File::operator=(H5File&& other) noexcept {
  if (this != &other) {
    if (id_ >= 0) H5Fclose(id_);
    path_ = std::move(other.path_);
    id_ = other.id_;
    other.id_ = -1;
  }
  return *this;
}
H5File::~H5File() {
  if (id_ >= 0) H5Fclose(id_);
}

void H5File::Close() {
  if (id_ < 0) return;
  const herr_t status = H5Fclose(id_);
  id_ = -1;
  CheckWrite(status, path_, "", "close the file (disk full?)");
}

bool H5File::Exists(const std::string& object) const {
  // H5Lexists needs every intermediate link to exist, so walk the path.
  std::string partial;
  size_t pos = 0;
  while (pos != std::string::npos) {
    const size_t next = object.find('/', pos + 1);
    partial = object.substr(0, next);
    if (!partial.empty() && partial != "/" && H5Lexists(id_, partial.c_str(), H5P_DEFAULT) <= 0) return false;
    pos = next;
  }
  return true;
}

void H5File::CreateGroup(const std::string& group) {
  if (Exists(group)) return;
  Handle lcpl(H5Pcreate(H5P_LINK_CREATE));
  H5Pset_create_intermediate_group(lcpl.get(), 1);
  Handle gcpl(H5Pcreate(H5P_GROUP_CREATE));
  H5Pset_obj_track_times(gcpl.get(), 0);
  Handle g(H5Gcreate2(id_, group.c_str(), lcpl.get(), gcpl.get(), H5P_DEFAULT));
  if (!g.ok()) throw IoError(path_, group, "cannot create group");
}

std::vector<std::string> H5File::ListGroup(const std::string& group) const {
  Handle g(H5Gopen2(id_, group.c_str(), H5P_DEFAULT));
  if (!g.ok()) throw InputError(path_, group, "missing group");
  H5G_info_t info;
  Check(H5Gget_info(g.get(), &info), path_, group, "read the group");
  std::vector<std::string> names;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t len =
        H5Lget_name_by_idx(g.get(), ".", H5_INDEX_CRT_ORDER, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    // Creation order is only tracked when enabled; fall back to name order.
    const H5_index_t index = len >= 0 ? H5_INDEX_CRT_ORDER : H5_INDEX_NAME;
    const ssize_t n = H5Lget_name_by_idx(g.get(), ".", index, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (n < 0) throw InputError(path_, group, "cannot list group");
    std::string name(static_cast<size_t>(n), '\0');
    H5Lget_name_by_idx(g.get(), ".", index, H5_ITER_INC, i, name.data(), name.size() + 1, H5P_DEFAULT);
    names.push_back(name);
  }
  return names;
}

namespace {

std::string ApproximateBytes(double bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g bytes", bytes);
  return text;
}

// Above deflate's largest compression ratio (1032), with room for the filters' own bytes.
constexpr double kMaxCompression = 1100.0;

// The elements of `shape`, refused before allocation when the product overflows or needs more
// bytes than the machine has (a corrupted header must not become a std::bad_alloc or a kill).
std::int64_t CheckedElementCount(const std::vector<std::int64_t>& shape, std::size_t element_size,
                                 const std::string& path, const std::string& dataset) {
  const long pages = sysconf(_SC_PHYS_PAGES), page_size = sysconf(_SC_PAGE_SIZE);
  const double memory = pages > 0 && page_size > 0 ? static_cast<double>(pages) * page_size : 1e18;
  double bytes = static_cast<double>(element_size);
  std::int64_t total = 1;
  for (auto s : shape)
    if (s < 0) throw InputError(path, dataset, "negative dimension in the dataset's shape");
  if (std::find(shape.begin(), shape.end(), 0) != shape.end()) return 0;  // [huge, huge, 0] holds nothing
  for (auto s : shape) {
    bytes *= static_cast<double>(s);
    if (bytes > memory)
      throw InputError(path, dataset,
                       "its shape declares more bytes than this machine's memory (corrupt header?)");
    total *= s;  // below the memory, so within int64
  }
  return total;
}

}  // namespace

std::vector<std::int64_t> H5File::Shape(const std::string& dataset) const {
  Handle d = OpenDataset(id_, path_, dataset);
  Handle space(H5Dget_space(d.get()));
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0 || rank > 32) throw InputError(path_, dataset, "cannot read shape");
  std::vector<hsize_t> dims(static_cast<size_t>(rank));
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  // HDF5 lets a header declare any shape and stores only the chunks written: a few bytes of file may
  // declare gigabytes of fill values, which readers would allocate. Deflate (o4a's and h5py's
  // compression) shrinks data at most 1032-fold, so a dataset declaring more than that over what
  // the file stores was never written whole.
  Handle type(H5Dget_type(d.get()));
  double declared = static_cast<double>(H5Tget_size(type.get()));
  for (auto n : dims) declared *= static_cast<double>(n);
  const double stored = static_cast<double>(H5Dget_storage_size(d.get()));
  if (declared > kMaxCompression * stored + (1 << 20))
    throw InputError(path_, dataset,
                     "its shape declares " + ApproximateBytes(declared) + " but the file stores " +
                         ApproximateBytes(stored) + " (corrupt or never completely written)");
  return std::vector<std::int64_t>(dims.begin(), dims.end());
}

template <typename T>
void H5File::Write(const std::string& dataset, const std::vector<std::int64_t>& dims, const T* data,
                   const WriteOptions& options) {
  const auto hdims = ToH(dims);
  Handle space(H5Screate_simple(static_cast<int>(hdims.size()), hdims.data(), nullptr));
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE));
  H5Pset_obj_track_times(dcpl.get(), 0);  // no clock in the file: the same seed gives the same bytes
  std::int64_t total = 1;
  for (auto d : dims) total *= d;
  if (!dims.empty() && total > 0) {
    // Chunked even when the caller names no chunk shape, because only chunked data can carry a
    // Fletcher-32 checksum: rows of about 1 MiB.
    std::vector<hsize_t> chunk = ToH(options.chunk);
    if (chunk.empty()) {
      chunk = hdims;
      const double row_bytes = static_cast<double>(total / dims[0]) * sizeof(T);
      chunk[0] = static_cast<hsize_t>(
          std::clamp(static_cast<double>(1 << 20) / row_bytes, 1.0, static_cast<double>(dims[0])));
    }
    H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data());
    if (options.deflate_level > 0) H5Pset_deflate(dcpl.get(), options.deflate_level);
    H5Pset_fletcher32(dcpl.get());  // after deflate: the checksum covers the stored bytes
  }
  Handle lcpl(H5Pcreate(H5P_LINK_CREATE));
  H5Pset_create_intermediate_group(lcpl.get(), 1);
  Handle d(H5Dcreate2(id_, dataset.c_str(), NativeType(CodeOf<T>()), space.get(), lcpl.get(), dcpl.get(),
                      H5P_DEFAULT));
  if (!d.ok()) throw IoError(path_, dataset, "cannot create dataset (exists already?)");
  if (total > 0)
    CheckWrite(H5Dwrite(d.get(), NativeType(CodeOf<T>()), H5S_ALL, H5S_ALL, H5P_DEFAULT, data), path_,
               dataset, "write (disk full?)");
}

template <typename T>
std::vector<T> H5File::Read(const std::string& dataset, std::vector<std::int64_t>* dims) const {
  Handle d = OpenDataset(id_, path_, dataset);
  CheckElementType(d.get(), CodeOf<T>(), path_, dataset);
  const auto shape = Shape(dataset);
  const std::int64_t total = CheckedElementCount(shape, sizeof(T), path_, dataset);
  std::vector<T> out(static_cast<size_t>(total));
  if (total > 0)
    Check(H5Dread(d.get(), NativeType(CodeOf<T>()), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), path_,
          dataset, "read failed: truncated or corrupt (checksum mismatch?)");
  if (dims) *dims = shape;
  return out;
}

template <typename T>
void H5File::ReadRows(const std::string& dataset, std::int64_t begin, std::int64_t count, T* out) const {
  Handle d = OpenDataset(id_, path_, dataset);
  CheckElementType(d.get(), CodeOf<T>(), path_, dataset);
  const auto shape = Shape(dataset);
  if (shape.empty() || begin < 0 || count < 0 || begin + count > shape[0])
    throw InputError(path_, dataset, "row range out of bounds");
  if (count == 0) return;
  Handle space(H5Dget_space(d.get()));
  std::vector<hsize_t> start(shape.size(), 0), extent = ToH(shape);
  start[0] = static_cast<hsize_t>(begin);
  extent[0] = static_cast<hsize_t>(count);
  H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start.data(), nullptr, extent.data(), nullptr);
  Handle mem(H5Screate_simple(static_cast<int>(extent.size()), extent.data(), nullptr));
  Check(H5Dread(d.get(), NativeType(CodeOf<T>()), mem.get(), space.get(), H5P_DEFAULT, out), path_, dataset,
        "read failed: truncated or corrupt (checksum mismatch?)");
}

template <typename T>
H5File::Appender H5File::CreateAppender(const std::string& dataset, const std::vector<std::int64_t>& row_dims,
                                        std::int64_t chunk_rows, int deflate_level) {
  std::vector<hsize_t> dims{0}, maxdims{H5S_UNLIMITED}, chunk{static_cast<hsize_t>(chunk_rows)};
  for (auto r : row_dims) {
    dims.push_back(static_cast<hsize_t>(r));
    maxdims.push_back(static_cast<hsize_t>(r));
    chunk.push_back(static_cast<hsize_t>(r));
  }
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), maxdims.data()));
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE));
  H5Pset_obj_track_times(dcpl.get(), 0);  // no clock in the file: the same seed gives the same bytes
  H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data());
  if (deflate_level > 0) H5Pset_deflate(dcpl.get(), deflate_level);
  H5Pset_fletcher32(dcpl.get());  // a flipped byte in a chunk fails its read, naming the dataset
  Handle lcpl(H5Pcreate(H5P_LINK_CREATE));
  H5Pset_create_intermediate_group(lcpl.get(), 1);
  const hid_t d = H5Dcreate2(id_, dataset.c_str(), NativeType(CodeOf<T>()), space.get(), lcpl.get(),
                             dcpl.get(), H5P_DEFAULT);
  if (d < 0) throw IoError(path_, dataset, "cannot create dataset");
  return Appender(path_, dataset, d, row_dims, CodeOf<T>());
}

H5File::Appender::Appender(std::string file, std::string name, std::int64_t id,
                           std::vector<std::int64_t> row_dims, int type_code)
    : file_(std::move(file)),
      name_(std::move(name)),
      id_(id),
      row_dims_(std::move(row_dims)),
      type_code_(type_code) {}
H5File::Appender::Appender(Appender&& o) noexcept
    : file_(std::move(o.file_)),
      name_(std::move(o.name_)),
      id_(o.id_),
      row_dims_(std::move(o.row_dims_)),
      type_code_(o.type_code_),
      rows_(o.rows_) {
  o.id_ = -1;
}
H5File::Appender::~Appender() {
  if (id_ >= 0) H5Dclose(id_);
}

template <typename T>
void H5File::Appender::Append(const T* rows, std::int64_t count) {
  O4A_CHECK(CodeOf<T>() == type_code_, "Appender element type mismatch");
  if (count <= 0) return;
  std::vector<hsize_t> dims{static_cast<hsize_t>(rows_ + count)};
  for (auto r : row_dims_) dims.push_back(static_cast<hsize_t>(r));
  CheckWrite(H5Dset_extent(id_, dims.data()), file_, name_, "extend dataset");
  Handle space(H5Dget_space(id_));
  std::vector<hsize_t> start(dims.size(), 0), extent = dims;
  start[0] = static_cast<hsize_t>(rows_);
  extent[0] = static_cast<hsize_t>(count);
  H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start.data(), nullptr, extent.data(), nullptr);
  Handle mem(H5Screate_simple(static_cast<int>(extent.size()), extent.data(), nullptr));
  CheckWrite(H5Dwrite(id_, NativeType(type_code_), mem.get(), space.get(), H5P_DEFAULT, rows), file_, name_,
             "append (disk full?)");
  rows_ += count;
}

void H5File::WriteAttribute(const std::string& object, const std::string& name, const std::string& value) {
  // Variable-length UTF-8, which h5py reads back as str.
  Handle obj = OpenObject(id_, path_, object);
  Handle type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  Handle space(H5Screate(H5S_SCALAR));
  if (H5Aexists(obj.get(), name.c_str()) > 0) H5Adelete(obj.get(), name.c_str());
  Handle attr(H5Acreate2(obj.get(), name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT));
  if (!attr.ok()) throw IoError(path_, object + "@" + name, "cannot create attribute");
  const char* text = value.c_str();
  CheckWrite(H5Awrite(attr.get(), type.get(), &text), path_, object + "@" + name, "write attribute");
}

namespace {
template <typename T>
void WriteScalarAttribute(hid_t file, const std::string& path, const std::string& object,
                          const std::string& name, T value) {
  Handle obj = OpenObject(file, path, object);
  Handle space(H5Screate(H5S_SCALAR));
  if (H5Aexists(obj.get(), name.c_str()) > 0) H5Adelete(obj.get(), name.c_str());
  Handle attr(
      H5Acreate2(obj.get(), name.c_str(), NativeType(CodeOf<T>()), space.get(), H5P_DEFAULT, H5P_DEFAULT));
  if (!attr.ok()) throw IoError(path, object + "@" + name, "cannot create attribute");
  CheckWrite(H5Awrite(attr.get(), NativeType(CodeOf<T>()), &value), path, object + "@" + name,
             "write attribute");
}

// An attribute holding one value: HDF5 reads every element of an array attribute, which would
// overrun the single value o4a reads into.
Handle OpenAttribute(hid_t file, const std::string& path, const std::string& object,
                     const std::string& name) {
  Handle obj = OpenObject(file, path, object);
  if (H5Aexists(obj.get(), name.c_str()) <= 0)
    throw InputError(path, object + "@" + name, "missing attribute");
  Handle attr(H5Aopen(obj.get(), name.c_str(), H5P_DEFAULT));
  if (!attr.ok()) throw InputError(path, object + "@" + name, "cannot open attribute");
  Handle space(H5Aget_space(attr.get()));
  if (H5Sget_simple_extent_npoints(space.get()) != 1)
    throw InputError(path, object + "@" + name, "expected a single value, not an array");
  return attr;
}

template <typename T>
T ReadScalarAttribute(hid_t file, const std::string& path, const std::string& object,
                      const std::string& name) {
  Handle attr = OpenAttribute(file, path, object, name);
  Handle type(H5Aget_type(attr.get()));
  const H5T_class_t cls = H5Tget_class(type.get());
  if (cls != H5T_INTEGER && cls != H5T_FLOAT)
    throw InputError(path, object + "@" + name, "attribute is not a number");
  T value{};
  Check(H5Aread(attr.get(), NativeType(CodeOf<T>()), &value), path, object + "@" + name, "read attribute");
  return value;
}
}  // namespace

void H5File::WriteAttribute(const std::string& object, const std::string& name, std::int64_t value) {
  WriteScalarAttribute(id_, path_, object, name, value);
}
void H5File::WriteAttribute(const std::string& object, const std::string& name, double value) {
  WriteScalarAttribute(id_, path_, object, name, value);
}

bool H5File::HasAttribute(const std::string& object, const std::string& name) const {
  if (!Exists(object)) return false;
  Handle obj(H5Oopen(id_, object.c_str(), H5P_DEFAULT));
  return obj.ok() && H5Aexists(obj.get(), name.c_str()) > 0;
}

std::string H5File::ReadStringAttribute(const std::string& object, const std::string& name) const {
  Handle attr = OpenAttribute(id_, path_, object, name);
  Handle type(H5Aget_type(attr.get()));
  if (H5Tget_class(type.get()) != H5T_STRING)
    throw InputError(path_, object + "@" + name, "attribute is not a string");
  if (H5Tis_variable_str(type.get()) > 0) {
    // Variable-length strings, as h5py writes them, live in the global heap, which HDF5 trusts.
    detail::CheckVariableStringHeap(id_, attr.get(), path_, object + "@" + name);
    Handle mem(H5Tcopy(H5T_C_S1));
    H5Tset_size(mem.get(), H5T_VARIABLE);
    H5Tset_cset(mem.get(), H5Tget_cset(type.get()));  // HDF5 will not convert ASCII <-> UTF-8
    char* buffer = nullptr;
    Check(H5Aread(attr.get(), mem.get(), &buffer), path_, object + "@" + name, "read attribute");
    std::string value = buffer ? buffer : "";
    H5free_memory(buffer);
    return value;
  }
  const size_t size = H5Tget_size(type.get());
  std::string value(size, '\0');
  Check(H5Aread(attr.get(), type.get(), value.data()), path_, object + "@" + name, "read attribute");
  while (!value.empty() && value.back() == '\0') value.pop_back();
  return value;
}

std::int64_t H5File::ReadIntAttribute(const std::string& object, const std::string& name) const {
  return ReadScalarAttribute<std::int64_t>(id_, path_, object, name);
}
double H5File::ReadDoubleAttribute(const std::string& object, const std::string& name) const {
  return ReadScalarAttribute<double>(id_, path_, object, name);
}

void WriteH5Atomically(const std::string& path, const std::function<void(H5File&)>& fill) {
  const std::string partial = path + ".partial";
  TempFileGuard guard(partial);
  try {
    H5File f = H5File::Create(partial);
    fill(f);
    f.Close();
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(partial, ignored);
    throw;
  }
  std::error_code ec;
  std::filesystem::rename(partial, path, ec);
  if (ec) throw IoError(path, "", "cannot move the finished file into place: " + ec.message());
}

#define O4A_INSTANTIATE(T)                                                                                  \
  template void H5File::Write<T>(const std::string&, const std::vector<std::int64_t>&, const T*,            \
                                 const WriteOptions&);                                                      \
  template std::vector<T> H5File::Read<T>(const std::string&, std::vector<std::int64_t>*) const;            \
  template void H5File::ReadRows<T>(const std::string&, std::int64_t, std::int64_t, T*) const;              \
  template H5File::Appender H5File::CreateAppender<T>(const std::string&, const std::vector<std::int64_t>&, \
                                                      std::int64_t, int);                                   \
  template void H5File::Appender::Append<T>(const T*, std::int64_t);
O4A_INSTANTIATE(std::uint8_t)
O4A_INSTANTIATE(std::int8_t)
O4A_INSTANTIATE(std::int32_t)
O4A_INSTANTIATE(std::int64_t)
O4A_INSTANTIATE(float)
O4A_INSTANTIATE(double)
#undef O4A_INSTANTIATE

}  // namespace o4a
