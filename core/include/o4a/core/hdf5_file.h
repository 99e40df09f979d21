#pragma once
// A small RAII wrapper over the HDF5 C API for the project's files (datasets,
// embeddings, graphs). Every failure is an InputError naming the file and the object,
// so truncated or foreign files are reported, never crash.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace o4a {

class H5File {
 public:
  static H5File Create(const std::string& path);    // truncates an existing file
  static H5File OpenRead(const std::string& path);  // InputError when not a readable HDF5 file
  H5File(H5File&& other) noexcept;
  H5File& operator=(H5File&& other) noexcept;
  H5File(const H5File&) = delete;
  H5File& operator=(const H5File&) = delete;
  ~H5File();

  const std::string& path() const { return path_; }
  void Close();  // flushes; errors are reported (a destructor cannot throw)

  bool Exists(const std::string& object) const;
  void CreateGroup(const std::string& group);
  std::vector<std::string> ListGroup(const std::string& group) const;
  std::vector<std::int64_t> Shape(const std::string& dataset) const;

  struct WriteOptions {
    std::vector<std::int64_t> chunk;  // empty: contiguous
    int deflate_level = 0;            // 0: no compression
  };
  // T is one of uint8_t, int8_t, int32_t, int64_t, float, double.
  template <typename T>
  void Write(const std::string& dataset, const std::vector<std::int64_t>& dims, const T* data,
             const WriteOptions& options);
  template <typename T>
  void Write(const std::string& dataset, const std::vector<std::int64_t>& dims, const std::vector<T>& data) {
    Write(dataset, dims, data.data(), WriteOptions{});
  }
  // Reads a whole dataset, checking its element type class and rank.
  template <typename T>
  std::vector<T> Read(const std::string& dataset, std::vector<std::int64_t>* dims) const;
  // Reads rows [begin, begin + count) along the first dimension.
  template <typename T>
  void ReadRows(const std::string& dataset, std::int64_t begin, std::int64_t count, T* out) const;

  // A dataset that grows along its first dimension (streaming writes).
  class Appender {
   public:
    Appender(Appender&& other) noexcept;
    Appender(const Appender&) = delete;
    ~Appender();
    template <typename T>
    void Append(const T* rows, std::int64_t count);
    std::int64_t rows() const { return rows_; }

   private:
    friend class H5File;
    Appender(std::string file, std::string name, std::int64_t id, std::vector<std::int64_t> row_dims,
             int type_code);
    std::string file_, name_;
    std::int64_t id_ = -1;
    std::vector<std::int64_t> row_dims_;
    int type_code_;
    std::int64_t rows_ = 0;
  };
  template <typename T>
  Appender CreateAppender(const std::string& dataset, const std::vector<std::int64_t>& row_dims,
                          std::int64_t chunk_rows, int deflate_level);

  void WriteAttribute(const std::string& object, const std::string& name, const std::string& value);
  void WriteAttribute(const std::string& object, const std::string& name, std::int64_t value);
  void WriteAttribute(const std::string& object, const std::string& name, double value);
  bool HasAttribute(const std::string& object, const std::string& name) const;
  std::string ReadStringAttribute(const std::string& object, const std::string& name) const;
  std::int64_t ReadIntAttribute(const std::string& object, const std::string& name) const;
  double ReadDoubleAttribute(const std::string& object, const std::string& name) const;

 private:
  H5File(std::string path, std::int64_t id) : path_(std::move(path)), id_(id) {}
  std::string path_;
  std::int64_t id_ = -1;
};

// Creates "<path>.partial", lets `fill` write it, closes it and renames it into place,
// so a crash never leaves a file under `path` that looks complete.
void WriteH5Atomically(const std::string& path, const std::function<void(H5File&)>& fill);

}  // namespace o4a
