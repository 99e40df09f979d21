#include "h5_input.h"

#include <fuzzer/FuzzedDataProvider.h>
#include <hdf5.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>

#include "fuzz_support.h"
#include "o4a/core/text_file.h"

namespace o4a::fuzz {

namespace {

// HDF5's free lists keep no block over 64 kB, so every file a target opened allocated its metadata
// cache afresh, which under ASan is new memory to fault in: 70 % of the time of an HDF5 target.
// Unlimited lists reuse the blocks (in every target that links this file).
[[maybe_unused]] const bool kFreeListsKept = H5set_free_list_limits(-1, -1, -1, -1, -1, -1) >= 0;

// At most this many elements in a replaced dataset: shapes beyond it are declared, not written.
constexpr hsize_t kMaxWrittenElements = 1 << 14;

hid_t PickType(FuzzedDataProvider& in, std::size_t* size) {
  static const hid_t kTypes[] = {H5T_NATIVE_UINT8, H5T_NATIVE_INT8,   H5T_NATIVE_INT32, H5T_NATIVE_INT64,
                                 H5T_NATIVE_FLOAT, H5T_NATIVE_DOUBLE, H5T_NATIVE_UINT64};
  const hid_t type = in.PickValueInArray(kTypes);
  *size = H5Tget_size(type);
  return type;
}

void ReplaceDataset(hid_t file, const std::string& name, FuzzedDataProvider& in) {
  H5Ldelete(file, name.c_str(), H5P_DEFAULT);
  std::size_t element_size = 0;
  const hid_t type = PickType(in, &element_size);
  const int rank = in.ConsumeIntegralInRange(0, 4);
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  hsize_t total = 1;
  for (auto& d : dims) {
    // Mostly small; now and then a huge declared extent (never written).
    d = in.ConsumeIntegralInRange<int>(0, 15) == 0 ? in.ConsumeIntegral<std::uint32_t>()
                                                   : in.ConsumeIntegralInRange<hsize_t>(0, 8);
    total = d != 0 && total > ~hsize_t{0} / d ? ~hsize_t{0} : total * d;
  }
  const hid_t space = rank == 0 ? H5Screate(H5S_SCALAR) : H5Screate_simple(rank, dims.data(), nullptr);
  const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  if (rank > 0 && total > 0 && in.ConsumeBool()) {
    std::vector<hsize_t> chunk(dims.size());
    for (std::size_t i = 0; i < dims.size(); ++i) chunk[i] = std::min<hsize_t>(dims[i], 4);
    H5Pset_chunk(dcpl, rank, chunk.data());
    H5Pset_fletcher32(dcpl);
  }
  const hid_t dset = H5Dcreate2(file, name.c_str(), type, space, lcpl, dcpl, H5P_DEFAULT);
  if (dset >= 0 && total <= kMaxWrittenElements) {
    std::vector<std::uint8_t> bytes = in.ConsumeBytes<std::uint8_t>(total * element_size);
    bytes.resize(total * element_size, in.ConsumeIntegral<std::uint8_t>());
    if (total > 0) H5Dwrite(dset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data());
  }
  if (dset >= 0) H5Dclose(dset);
  H5Pclose(dcpl);
  H5Pclose(lcpl);
  H5Sclose(space);
}

void WriteAttribute(hid_t file, const std::string& object, const std::string& name, FuzzedDataProvider& in) {
  const hid_t obj = H5Oopen(file, object.c_str(), H5P_DEFAULT);
  if (obj < 0) return;
  H5Adelete(obj, name.c_str());
  const hid_t scalar = H5Screate(H5S_SCALAR);
  switch (in.ConsumeIntegralInRange(0, 4)) {
    case 0: {
      const std::int64_t v = in.ConsumeIntegral<std::int64_t>();
      const hid_t a = H5Acreate2(obj, name.c_str(), H5T_NATIVE_INT64, scalar, H5P_DEFAULT, H5P_DEFAULT);
      if (a >= 0) H5Awrite(a, H5T_NATIVE_INT64, &v), H5Aclose(a);
      break;
    }
    case 1: {
      std::uint64_t bits = in.ConsumeIntegral<std::uint64_t>();
      double v;
      static_assert(sizeof v == sizeof bits);
      std::memcpy(&v, &bits, sizeof v);
      const hid_t a = H5Acreate2(obj, name.c_str(), H5T_NATIVE_DOUBLE, scalar, H5P_DEFAULT, H5P_DEFAULT);
      if (a >= 0) H5Awrite(a, H5T_NATIVE_DOUBLE, &v), H5Aclose(a);
      break;
    }
    case 2:
    case 3: {  // variable-length (as o4a and h5py write) or fixed-length text
      const std::string text = in.ConsumeRandomLengthString(96);
      const hid_t type = H5Tcopy(H5T_C_S1);
      const bool variable = in.ConsumeBool();
      H5Tset_size(type, variable ? H5T_VARIABLE : std::max<std::size_t>(text.size(), 1));
      const hid_t a = H5Acreate2(obj, name.c_str(), type, scalar, H5P_DEFAULT, H5P_DEFAULT);
      if (a >= 0) {
        const char* p = text.c_str();
        std::string fixed = text;
        fixed.resize(std::max<std::size_t>(text.size(), 1), '\0');
        H5Awrite(a, type, variable ? static_cast<const void*>(&p) : fixed.data());
        H5Aclose(a);
      }
      H5Tclose(type);
      break;
    }
    default: {  // an array where a scalar belongs
      const hsize_t n = in.ConsumeIntegralInRange<hsize_t>(0, 3);
      std::vector<std::int32_t> v(n);
      for (auto& x : v) x = in.ConsumeIntegral<std::int32_t>();
      const hid_t space = H5Screate_simple(1, &n, nullptr);
      const hid_t a = H5Acreate2(obj, name.c_str(), H5T_NATIVE_INT32, space, H5P_DEFAULT, H5P_DEFAULT);
      if (a >= 0) H5Awrite(a, H5T_NATIVE_INT32, v.data()), H5Aclose(a);
      H5Sclose(space);
    }
  }
  H5Sclose(scalar);
  H5Oclose(obj);
}

template <typename T>
const T& Pick(FuzzedDataProvider& in, const std::vector<T>& items) {
  return items[in.ConsumeIntegralInRange<std::size_t>(0, items.size() - 1)];
}

void Edit(const std::string& path, FuzzedDataProvider& in, const H5Vocabulary& vocab) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (file < 0) return;
  for (int edits = 0; edits < 12 && in.remaining_bytes() > 0; ++edits) {
    switch (in.ConsumeIntegralInRange(0, 4)) {
      case 0:
        if (!vocab.datasets.empty()) ReplaceDataset(file, Pick(in, vocab.datasets), in);
        break;
      case 1:
        if (!vocab.datasets.empty()) H5Ldelete(file, Pick(in, vocab.datasets).c_str(), H5P_DEFAULT);
        break;
      case 2:
      case 3:
        if (!vocab.attributes.empty()) {
          const auto& [object, name] = Pick(in, vocab.attributes);
          if (in.ConsumeIntegralInRange(0, 7) == 0)
            H5Adelete_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT);
          else
            WriteAttribute(file, object, name, in);
        }
        break;
      default:
        if (!vocab.groups.empty()) {
          // Empty groups where the reader expects data. (H5Ocopy within the file is not used:
          // after it HDF5 1.10.8's H5Fclose can fail and leave the file open, to crash at exit.)
          const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
          H5Pset_create_intermediate_group(lcpl, 1);
          const hid_t g = H5Gcreate2(file, Pick(in, vocab.groups).c_str(), lcpl, H5P_DEFAULT, H5P_DEFAULT);
          if (g >= 0) H5Gclose(g);
          H5Pclose(lcpl);
        }
    }
  }
  H5Fclose(file);
}

}  // namespace

void BuildH5Input(const std::uint8_t* data, std::size_t size, const std::string& valid,
                  const H5Vocabulary& vocab, const std::string& out) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // edits that HDF5 refuses are simply not made
  // O4A_FUZZ_HDF5_RAW=0 (the short runs of ./run test): edits only, since bytes given as the file
  // soon reach HDF5's own crashes on corrupt global heaps (BENCHMARKS.md, "Fuzzing").
  static const bool raw = [] {
    const char* v = std::getenv("O4A_FUZZ_HDF5_RAW");
    return !(v && std::string(v) == "0");
  }();
  if (size == 0 || (raw && data[0] % 2 == 0)) {
    WriteBytes(out, size ? data + 1 : data, size ? size - 1 : 0);
    return;
  }
  // The well-formed file's bytes, read once. (std::filesystem::copy_file fails with EINTR when
  // libFuzzer's timeout alarm arrives during the copy; the streams retry.)
  static std::map<std::string, std::string> templates;
  auto it = templates.find(valid);
  if (it == templates.end()) it = templates.emplace(valid, ReadTextFile(valid, "fuzz template")).first;
  WriteBytes(out, reinterpret_cast<const std::uint8_t*>(it->second.data()), it->second.size());
  FuzzedDataProvider in(data + 1, size - 1);
  Edit(out, in, vocab);
}

void CheckNothingLeftOpen() {
  const ssize_t open = H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL);
  if (open <= 0) return;
  std::vector<hid_t> ids(static_cast<std::size_t>(open));
  H5Fget_obj_ids(H5F_OBJ_ALL, H5F_OBJ_ALL, ids.size(), ids.data());
  // Types only: H5Iget_name and H5Fget_name crash on a file HDF5 failed to close.
  for (const hid_t id : ids)
    std::fprintf(stderr, "o4a fuzz: HDF5 object left open after the input (H5I type %d)\n",
                 static_cast<int>(H5Iget_type(id)));
  std::abort();
}

}  // namespace o4a::fuzz
