#include "hdf5_global_heap.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <mutex>

#include "o4a/core/errors.h"

namespace o4a::detail {

namespace {

// An opaque type with this tag receives a variable-length string's bytes as stored (its length, the
// heap address and the object's index) through the conversion below, without HDF5 reading the heap.
constexpr const char* kRawTag = "o4a.raw_variable_string";

// A "conversion" from a variable-length string to the tagged opaque type of its stored size: it
// leaves the stored bytes as they are. HDF5 offers it only that pair (INIT declines the rest).
herr_t KeepStoredBytes(hid_t src, hid_t dst, H5T_cdata_t* cdata, size_t, size_t, size_t, void*, void*,
                       hid_t) {
  if (cdata->command != H5T_CONV_INIT) return 0;
  if (H5Tget_class(dst) != H5T_OPAQUE || H5Tis_variable_str(src) <= 0) return -1;
  char* tag = H5Tget_tag(dst);
  const bool ours = tag != nullptr && std::strcmp(tag, kRawTag) == 0;
  H5free_memory(tag);
  if (!ours || H5Tget_size(src) != H5Tget_size(dst)) return -1;
  cdata->need_bkg = H5T_BKG_NO;
  return 0;
}

void RegisterOnce() {
  static std::once_flag once;
  std::call_once(once, [] {
    const hid_t src = H5Tcopy(H5T_C_S1);
    H5Tset_size(src, H5T_VARIABLE);
    const hid_t dst = H5Tcreate(H5T_OPAQUE, 16);
    H5Tset_tag(dst, kRawTag);
    H5Tregister(H5T_PERS_SOFT, "o4a keep stored variable string", src, dst, KeepStoredBytes);
    H5Tclose(dst);
    H5Tclose(src);
  });
}

std::uint64_t LittleEndian(const std::uint8_t* p, std::size_t bytes) {
  std::uint64_t v = 0;
  for (std::size_t i = bytes; i-- > 0;) v = (v << 8) | p[i];
  return v;
}

struct Layout {
  std::size_t address_bytes = 8;
  std::size_t length_bytes = 8;
  std::uint64_t base = 0;  // the user block, which file addresses skip
};

Layout LayoutOf(hid_t file) {
  Layout layout;
  const hid_t fcpl = H5Fget_create_plist(file);
  if (fcpl < 0) return layout;
  std::size_t address = 8, length = 8;
  hsize_t user_block = 0;
  if (H5Pget_sizes(fcpl, &address, &length) >= 0)
    layout.address_bytes = address, layout.length_bytes = length;
  if (H5Pget_userblock(fcpl, &user_block) >= 0) layout.base = user_block;
  H5Pclose(fcpl);
  return layout;
}

// The file as HDF5 reads it: the sec2 driver's own descriptor (so that a file renamed over the
// path meanwhile is not the one checked), else the path opened anew.
class FileBytes {
 public:
  FileBytes(hid_t file, const std::string& path) {
    const hid_t fapl = H5Fget_access_plist(file);
    void* handle = nullptr;
    if (fapl >= 0 && H5Pget_driver(fapl) == H5FD_SEC2 && H5Fget_vfd_handle(file, fapl, &handle) >= 0 &&
        handle)
      fd_ = *static_cast<int*>(handle);
    if (fapl >= 0) H5Pclose(fapl);
    if (fd_ < 0) fd_ = owned_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    struct stat st {};
    if (fd_ >= 0 && ::fstat(fd_, &st) == 0) size_ = static_cast<std::uint64_t>(st.st_size);
  }
  ~FileBytes() {
    if (owned_ >= 0) ::close(owned_);
  }
  FileBytes(const FileBytes&) = delete;
  bool ok() const { return fd_ >= 0; }
  std::uint64_t size() const { return size_; }
  bool Read(std::uint64_t at, void* out, std::size_t bytes) const {
    auto* p = static_cast<char*>(out);
    while (bytes > 0) {
      const ssize_t n = ::pread(fd_, p, bytes, static_cast<off_t>(at));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return false;
      p += n, at += static_cast<std::uint64_t>(n), bytes -= static_cast<std::size_t>(n);
    }
    return true;
  }

 private:
  int fd_ = -1, owned_ = -1;
  std::uint64_t size_ = 0;
};

std::size_t Align8(std::size_t bytes) { return (bytes + 7) / 8 * 8; }

}  // namespace

void CheckVariableStringHeap(hid_t file, hid_t attribute, const std::string& path, const std::string& field) {
  RegisterOnce();
  const auto corrupt = [&](const std::string& what) {
    return InputError(path, field, "corrupt string storage (HDF5 global heap): " + what);
  };
  const Layout layout = LayoutOf(file);
  if (layout.address_bytes > 8 || layout.length_bytes > 8 || layout.address_bytes == 0 ||
      layout.length_bytes == 0)
    throw corrupt("unsupported address or length size");

  // The stored reference: length (4 bytes), the collection's address, the object's index (4 bytes).
  // HDF5 copies that many bytes out of what the attribute stores, which a corrupt datatype message
  // may have declared shorter.
  const std::size_t stored_bytes = 4 + layout.address_bytes + 4;
  if (H5Aget_storage_size(attribute) < stored_bytes) throw corrupt("the attribute stores too few bytes");
  const hid_t raw_type = H5Tcreate(H5T_OPAQUE, stored_bytes);
  H5Tset_tag(raw_type, kRawTag);
  std::uint8_t stored[4 + 8 + 4] = {};
  const herr_t read = H5Aread(attribute, raw_type, stored);
  H5Tclose(raw_type);
  if (read < 0) throw InputError(path, field, "HDF5 failed to read attribute");
  const std::uint64_t length = LittleEndian(stored, 4);
  const std::uint64_t address = LittleEndian(stored + 4, layout.address_bytes);
  const std::uint64_t index = LittleEndian(stored + 4 + layout.address_bytes, 4);
  if (address == 0) return;  // a null string: HDF5 reads no heap for it

  // Unflushed writes of this process are not on disk yet.
  unsigned intent = 0;
  if (H5Fget_intent(file, &intent) >= 0 && (intent & H5F_ACC_RDWR)) H5Fflush(file, H5F_SCOPE_LOCAL);
  const FileBytes bytes(file, path);
  if (!bytes.ok()) throw IoError(path, field, "cannot reopen the file to check its string storage");
  // Both headers are padded to 8 bytes (H5HGpkg.h).
  const std::size_t header_bytes = Align8(4 + 1 + 3 + layout.length_bytes);
  const std::size_t object_header_bytes = Align8(2 + 2 + 4 + layout.length_bytes);
  const std::uint64_t start = layout.base + address;
  if (start < address || start > bytes.size() || bytes.size() - start < header_bytes)
    throw corrupt("collection address beyond the end of the file");

  std::uint8_t header[16] = {};
  if (!bytes.Read(start, header, header_bytes) || std::memcmp(header, "GCOL", 4) != 0)
    throw corrupt("no collection at the string's address");
  if (header[4] != 1) throw corrupt("unknown collection version " + std::to_string(header[4]));
  const std::uint64_t size = LittleEndian(header + 8, layout.length_bytes);
  constexpr std::uint64_t kMinimumCollection = 4096;  // HDF5 never writes a smaller one
  if (size < kMinimumCollection || size > bytes.size() - start) throw corrupt("collection size out of range");

  // The walk of HDF5's H5HG__cache_heap_deserialize, refusing what would send it past the end or
  // leave it in place; index 0 is the free space, whose size includes its header. Only the object
  // headers are read.
  bool found = false;
  std::uint64_t object_size = 0;
  for (std::uint64_t p = header_bytes; p < size;) {
    if (p + object_header_bytes > size) break;  // too short for an object: free space
    std::uint8_t object[16] = {};
    if (!bytes.Read(start + p, object, object_header_bytes)) throw corrupt("collection cut short");
    const std::uint64_t id = LittleEndian(object, 2);
    const std::uint64_t stored_size = LittleEndian(object + 8, layout.length_bytes);
    if (stored_size > size) throw corrupt("an object larger than its collection");
    const std::uint64_t need = id > 0 ? object_header_bytes + Align8(stored_size) : stored_size;
    if (need == 0 || need > size - p) throw corrupt("an object runs past the collection's end");
    if (id == index && id > 0) found = true, object_size = stored_size;
    p += need;
  }
  if (!found) throw corrupt("the string's object " + std::to_string(index) + " is not in its collection");
  // HDF5 copies the object into a buffer of the string's length.
  if (object_size != length)
    throw corrupt("the string's object holds " + std::to_string(object_size) + " bytes, not " +
                  std::to_string(length));
}

}  // namespace o4a::detail
