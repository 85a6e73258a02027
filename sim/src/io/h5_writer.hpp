// H5Writer: writes one HDF5 file to "<path>.tmp" and renames it to <path> only on commit(), after
// an fsync, so a crash leaves either the previous <path> or the new one, complete.
// Contract: same calls give a bit-identical file (no time stamps, fixed format); errors throw.
// Datasets of kFilterBytes or more, and every appended dataset, are chunked and compressed
// (shuffle, then deflate at kDeflateLevel); smaller ones are contiguous.
#pragma once
#include <hdf5.h>

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace chute {

// The output cannot be written (directory missing, disk full, HDF5 failure); exit status 1.
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

namespace detail {

// Owns one HDF5 identifier and closes it with the matching H5?close function.
class H5Id {
 public:
  using Closer = herr_t (*)(hid_t);
  H5Id() = default;
  H5Id(hid_t id, Closer close) : id_(id), close_(close) {}
  H5Id(H5Id&& o) noexcept : id_(std::exchange(o.id_, H5I_INVALID_HID)), close_(o.close_) {}
  H5Id& operator=(H5Id&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, H5I_INVALID_HID);
      close_ = o.close_;
    }
    return *this;
  }
  H5Id(const H5Id&) = delete;
  H5Id& operator=(const H5Id&) = delete;
  ~H5Id() { reset(); }
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  herr_t reset() noexcept {
    herr_t status = 0;
    if (id_ >= 0 && close_ != nullptr) status = close_(id_);
    id_ = H5I_INVALID_HID;
    return status;
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer close_ = nullptr;
};

// Switches off HDF5's automatic error printing (idempotent).
void quiet_hdf5();
// The innermost message on the HDF5 error stack (then clears it), or "" when empty.
std::string h5_error_detail();

inline hid_t h5_mem_type(const double*) { return H5T_NATIVE_DOUBLE; }
inline hid_t h5_mem_type(const std::int64_t*) { return H5T_NATIVE_INT64; }
inline hid_t h5_mem_type(const std::uint64_t*) { return H5T_NATIVE_UINT64; }
inline hid_t h5_mem_type(const std::int32_t*) { return H5T_NATIVE_INT32; }
inline hid_t h5_file_type(const double*) { return H5T_IEEE_F64LE; }
inline hid_t h5_file_type(const std::int64_t*) { return H5T_STD_I64LE; }
inline hid_t h5_file_type(const std::uint64_t*) { return H5T_STD_U64LE; }
inline hid_t h5_file_type(const std::int32_t*) { return H5T_STD_I32LE; }

}  // namespace detail

template <class T>
class H5Appender;

class H5Writer {
 public:
  static constexpr hsize_t kFilterBytes = 32768;  // smallest dataset written compressed
  static constexpr hsize_t kChunkBytes = 262144;  // target chunk size (whole rows where they fit)
  static constexpr unsigned kDeflateLevel = 4;

  explicit H5Writer(std::string final_path);
  ~H5Writer();
  H5Writer(const H5Writer&) = delete;
  H5Writer& operator=(const H5Writer&) = delete;

  // Creates the group and any missing parents ("/a/b/c").
  void group(const std::string& path);

  // Writes a dataset of shape dims (product must equal data.size(); {} = scalar) with a string
  // attribute `units` ("1" dimensionless, "count" for counts); parents are created as needed.
  void dataset(const std::string& path, const std::vector<double>& data, std::vector<hsize_t> dims,
               const std::string& units);
  void dataset(const std::string& path, const std::vector<std::int64_t>& data,
               std::vector<hsize_t> dims, const std::string& units);
  void dataset(const std::string& path, const std::vector<std::uint64_t>& data,
               std::vector<hsize_t> dims, const std::string& units);
  void dataset(const std::string& path, const std::vector<std::int32_t>& data,
               std::vector<hsize_t> dims, const std::string& units);

  // Makes the existing dataset `path` a dimension scale (H5DSset_scale) named by its last path
  // component, as netCDF-4 names a coordinate variable.
  void scale(const std::string& path);
  // Attaches the dimension scale scales[k] (a path; "" for none) to axis k of the dataset `path`.
  void attach_scales(const std::string& path, const std::vector<std::string>& scales);

  // Sets (or replaces) an attribute on an existing group or dataset ("/" = root).
  void attr(const std::string& object_path, const std::string& name, double value);
  void attr(const std::string& object_path, const std::string& name, std::int64_t value);
  void attr(const std::string& object_path, const std::string& name, std::uint64_t value);
  void attr(const std::string& object_path, const std::string& name, const std::string& value);
  void attr(const std::string& object_path, const std::string& name, const char* value);
  void attr(const std::string& object_path, const std::string& name,
            const std::vector<double>& value);

  // Flushes and closes the .tmp and syncs it to disk; nothing can be written after it.
  void seal();
  // Seals (if not yet sealed), renames the .tmp to the final path and syncs the directory.
  // Every appender must be finished.
  void commit();

  const std::string& final_path() const { return final_path_; }
  const std::string& tmp_path() const { return tmp_path_; }

 private:
  template <class T>
  friend class H5Appender;
  template <class T>
  void write_dataset(const std::string& path, const std::vector<T>& data,
                     const std::vector<hsize_t>& dims, const std::string& units);
  void write_attr(const std::string& object_path, const std::string& name, hid_t file_type,
                  hid_t mem_type, hid_t space, const void* buf);
  void ensure_parent(const std::string& path);
  detail::H5Id open_dataset(const std::string& path) const;
  void require_open(const char* op, const std::string& path) const;
  [[noreturn]] void fail(const std::string& op, const std::string& path) const;

  std::string final_path_;
  std::string tmp_path_;
  detail::H5Id gcpl_;
  detail::H5Id dcpl_;
  detail::H5Id file_;
  int open_appenders_ = 0;
  bool sealed_ = false, committed_ = false;
};

// Appends rows to an extendible chunked dataset (chunks of kBlockRows rows), buffering one
// block in memory. columns == 0 gives a 1-D dataset (one value per row), else rows x columns.
// Must not outlive its writer; call finish() before the writer's commit().
template <class T>
class H5Appender {
 public:
  static constexpr hsize_t kBlockRows = 65536;
  H5Appender(H5Writer& writer, const std::string& path, std::size_t columns,
             const std::string& units);
  ~H5Appender();
  H5Appender(const H5Appender&) = delete;
  H5Appender& operator=(const H5Appender&) = delete;

  // Reads max(columns, 1) values from row.
  void append(const T* row);
  void finish();
  std::uint64_t rows() const { return written_ + buffered_; }

 private:
  void flush_block();

  H5Writer* writer_;
  std::string path_;
  std::size_t columns_;
  std::size_t width_;
  detail::H5Id dset_;
  std::vector<T> buffer_;
  hsize_t written_ = 0;
  hsize_t buffered_ = 0;
  bool finished_ = false;
};

using H5DoubleAppender = H5Appender<double>;
using H5Int64Appender = H5Appender<std::int64_t>;

}  // namespace chute
