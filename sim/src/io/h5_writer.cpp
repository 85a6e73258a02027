// H5Writer and H5Appender: HDF5 C API output with time tracking off and fixed format bounds.
// Contract: the final file appears only on commit(), synced; any failure throws OutputError.
#include "io/h5_writer.hpp"

#include <fcntl.h>
#include <hdf5_hl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <functional>
#include <numeric>
#include <system_error>

#include "io/output_path.hpp"

namespace chute {
namespace detail {

void quiet_hdf5() {
  static const bool done = [] {
    H5open();
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)done;
}

std::string h5_error_detail() {
  std::string innermost;
  auto take_first = [](unsigned n, const H5E_error2_t* err, void* out) -> herr_t {
    if (n == 0 && err->desc != nullptr) *static_cast<std::string*>(out) = err->desc;
    return 0;
  };
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, take_first, &innermost);
  H5Eclear2(H5E_DEFAULT);
  return innermost;
}

}  // namespace detail

namespace {

using detail::H5Id;

// Prefixes "/a", "/a/b", ... of "/a/b/c" (leading slash optional, empty parts skipped).
std::vector<std::string> prefixes(const std::string& path) {
  std::vector<std::string> out;
  std::string current;
  std::size_t pos = 0;
  while (pos <= path.size()) {
    std::size_t next = path.find('/', pos);
    if (next == std::string::npos) next = path.size();
    if (next > pos) {
      current += "/" + path.substr(pos, next - pos);
      out.push_back(current);
    }
    pos = next + 1;
  }
  return out;
}

// Chunk shape of a dataset of shape dims with elements of `bytes`: whole trailing rows, as
// many leading indices as fit in kChunkBytes (at least one per axis).
std::vector<hsize_t> chunk_shape(const std::vector<hsize_t>& dims, hsize_t bytes) {
  std::vector<hsize_t> chunk(dims);
  for (std::size_t a = 0; a < chunk.size(); ++a) {
    const hsize_t rest = std::accumulate(chunk.begin() + static_cast<std::ptrdiff_t>(a) + 1,
                                         chunk.end(), bytes, std::multiplies<>());
    if (chunk[a] * rest <= H5Writer::kChunkBytes) break;
    chunk[a] = std::max<hsize_t>(1, H5Writer::kChunkBytes / rest);
    if (chunk[a] > 1) break;
  }
  return chunk;
}

// Adds the shuffle and deflate filters to a chunked dataset creation list; false on failure.
bool add_filters(hid_t dcpl) {
  return H5Pset_shuffle(dcpl) >= 0 && H5Pset_deflate(dcpl, H5Writer::kDeflateLevel) >= 0;
}

H5Id vlen_string_type() {
  H5Id type(H5Tcopy(H5T_C_S1), H5Tclose);
  if (!type.valid() || H5Tset_size(type.get(), H5T_VARIABLE) < 0 ||
      H5Tset_cset(type.get(), H5T_CSET_UTF8) < 0)
    return {};
  return type;
}

}  // namespace

H5Writer::H5Writer(std::string final_path)
    : final_path_(std::move(final_path)), tmp_path_(final_path_ + ".tmp") {
  detail::quiet_hdf5();
  H5Id fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
  H5Id fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  gcpl_ = H5Id(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
  dcpl_ = H5Id(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  if (!fcpl.valid() || !fapl.valid() || !gcpl_.valid() || !dcpl_.valid() ||
      H5Pset_obj_track_times(fcpl.get(), 0) < 0 || H5Pset_obj_track_times(gcpl_.get(), 0) < 0 ||
      H5Pset_obj_track_times(dcpl_.get(), 0) < 0 ||
      H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V18, H5F_LIBVER_V18) < 0 ||
      H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG) < 0)
    fail("cannot set up property lists for", tmp_path_);
  file_ = H5Id(H5Fcreate(tmp_path_.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()), H5Fclose);
  if (!file_.valid()) {  // the reason in words where it can be told, not HDF5's open flags
    const std::string detail = detail::h5_error_detail();
    std::string why = output_problem(tmp_path_);
    if (why.empty()) why = detail.empty() ? "HDF5 failure" : detail;
    throw OutputError("cannot create output '" + final_path_ + "': " + why);
  }
}

H5Writer::~H5Writer() {
  if (committed_) return;
  file_.reset();
  std::error_code ec;
  std::filesystem::remove(tmp_path_, ec);
}

void H5Writer::fail(const std::string& op, const std::string& path) const {
  std::string why = detail::h5_error_detail();
  throw OutputError("HDF5 output: " + op + " '" + path + "' in '" + tmp_path_ + "'" +
                    (why.empty() ? "" : ": " + why));
}

void H5Writer::require_open(const char* op, const std::string& path) const {
  if (!file_.valid())
    throw OutputError(std::string("HDF5 output: ") + op + " '" + path + "' after commit of '" +
                      final_path_ + "'");
}

void H5Writer::group(const std::string& path) {
  require_open("group", path);
  for (const std::string& p : prefixes(path)) {
    htri_t exists = H5Lexists(file_.get(), p.c_str(), H5P_DEFAULT);
    if (exists < 0) fail("cannot look up", p);
    if (exists > 0) {
      H5Id g(H5Gopen2(file_.get(), p.c_str(), H5P_DEFAULT), H5Gclose);
      if (!g.valid()) fail("exists and is not a group:", p);
      continue;
    }
    H5Id g(H5Gcreate2(file_.get(), p.c_str(), H5P_DEFAULT, gcpl_.get(), H5P_DEFAULT), H5Gclose);
    if (!g.valid()) fail("cannot create group", p);
  }
}

void H5Writer::ensure_parent(const std::string& path) {
  std::vector<std::string> parts = prefixes(path);
  if (parts.empty()) throw std::invalid_argument("HDF5 output: empty object path");
  if (parts.size() > 1) group(parts[parts.size() - 2]);
}

template <class T>
void H5Writer::write_dataset(const std::string& path, const std::vector<T>& data,
                             const std::vector<hsize_t>& dims, const std::string& units) {
  require_open("dataset", path);
  hsize_t count = std::accumulate(dims.begin(), dims.end(), hsize_t{1}, std::multiplies<>());
  if (count != data.size())
    throw std::invalid_argument("HDF5 output: dataset '" + path + "': dims give " +
                                std::to_string(count) + " elements, data has " +
                                std::to_string(data.size()));
  ensure_parent(path);
  H5Id space(dims.empty() ? H5Screate(H5S_SCALAR)
                          : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr),
             H5Sclose);
  if (!space.valid()) fail("cannot make dataspace for", path);
  const hid_t file_type = detail::h5_file_type(data.data());
  const hsize_t bytes = H5Tget_size(file_type);
  H5Id dcpl(H5Pcopy(dcpl_.get()), H5Pclose);
  if (!dcpl.valid()) fail("cannot set up dataset", path);
  if (count * bytes >= kFilterBytes) {
    const std::vector<hsize_t> chunk = chunk_shape(dims, bytes);
    if (H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data()) < 0 ||
        !add_filters(dcpl.get()))
      fail("cannot set up compression for", path);
  }
  H5Id dset(H5Dcreate2(file_.get(), path.c_str(), file_type, space.get(), H5P_DEFAULT, dcpl.get(),
                       H5P_DEFAULT),
            H5Dclose);
  if (!dset.valid()) fail("cannot create dataset", path);
  if (count > 0 && H5Dwrite(dset.get(), detail::h5_mem_type(data.data()), H5S_ALL, H5S_ALL,
                            H5P_DEFAULT, data.data()) < 0)
    fail("cannot write dataset", path);
  dset.reset();
  attr(path, "units", units);
}

void H5Writer::dataset(const std::string& path, const std::vector<double>& data,
                       std::vector<hsize_t> dims, const std::string& units) {
  write_dataset(path, data, dims, units);
}
void H5Writer::dataset(const std::string& path, const std::vector<std::int64_t>& data,
                       std::vector<hsize_t> dims, const std::string& units) {
  write_dataset(path, data, dims, units);
}
void H5Writer::dataset(const std::string& path, const std::vector<std::uint64_t>& data,
                       std::vector<hsize_t> dims, const std::string& units) {
  write_dataset(path, data, dims, units);
}
void H5Writer::dataset(const std::string& path, const std::vector<std::int32_t>& data,
                       std::vector<hsize_t> dims, const std::string& units) {
  write_dataset(path, data, dims, units);
}

detail::H5Id H5Writer::open_dataset(const std::string& path) const {
  H5Id d(H5Dopen2(file_.get(), path.c_str(), H5P_DEFAULT), H5Dclose);
  if (!d.valid()) fail("no dataset", path);
  return d;
}

void H5Writer::scale(const std::string& path) {
  require_open("scale", path);
  const H5Id d = open_dataset(path);
  const std::string name = path.substr(path.find_last_of('/') + 1);
  if (H5DSset_scale(d.get(), name.c_str()) < 0) fail("cannot make a dimension scale of", path);
}

void H5Writer::attach_scales(const std::string& path, const std::vector<std::string>& scales) {
  require_open("dimension scales of", path);
  const H5Id d = open_dataset(path);
  for (std::size_t k = 0; k < scales.size(); ++k) {
    if (scales[k].empty()) continue;
    const H5Id s = open_dataset(scales[k]);
    if (H5DSattach_scale(d.get(), s.get(), static_cast<unsigned>(k)) < 0)
      fail("cannot attach " + scales[k] + " to axis " + std::to_string(k) + " of", path);
  }
}

void H5Writer::write_attr(const std::string& object_path, const std::string& name, hid_t file_type,
                          hid_t mem_type, hid_t space, const void* buf) {
  std::string where = object_path + "@" + name;
  require_open("attribute", where);
  H5Id obj(H5Oopen(file_.get(), object_path.c_str(), H5P_DEFAULT), H5Oclose);
  if (!obj.valid()) fail("no object for attribute", where);
  htri_t exists = H5Aexists(obj.get(), name.c_str());
  if (exists < 0 || (exists > 0 && H5Adelete(obj.get(), name.c_str()) < 0))
    fail("cannot replace attribute", where);
  H5Id a(H5Acreate2(obj.get(), name.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!a.valid()) fail("cannot create attribute", where);
  if (H5Awrite(a.get(), mem_type, buf) < 0) fail("cannot write attribute", where);
}

void H5Writer::attr(const std::string& object_path, const std::string& name, double value) {
  H5Id space(H5Screate(H5S_SCALAR), H5Sclose);
  write_attr(object_path, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, space.get(), &value);
}

void H5Writer::attr(const std::string& object_path, const std::string& name, std::int64_t value) {
  H5Id space(H5Screate(H5S_SCALAR), H5Sclose);
  write_attr(object_path, name, H5T_STD_I64LE, H5T_NATIVE_INT64, space.get(), &value);
}

void H5Writer::attr(const std::string& object_path, const std::string& name, std::uint64_t value) {
  H5Id space(H5Screate(H5S_SCALAR), H5Sclose);
  write_attr(object_path, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, space.get(), &value);
}

void H5Writer::attr(const std::string& object_path, const std::string& name,
                    const std::string& value) {
  H5Id space(H5Screate(H5S_SCALAR), H5Sclose);
  H5Id type = vlen_string_type();
  if (!type.valid()) fail("cannot make string type for", object_path + "@" + name);
  const char* ptr = value.c_str();
  write_attr(object_path, name, type.get(), type.get(), space.get(), &ptr);
}

void H5Writer::attr(const std::string& object_path, const std::string& name, const char* value) {
  attr(object_path, name, std::string(value));
}

void H5Writer::attr(const std::string& object_path, const std::string& name,
                    const std::vector<double>& value) {
  hsize_t n = value.size();
  H5Id space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  write_attr(object_path, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, space.get(), value.data());
}

namespace {

// fsync of a file or a folder; false on failure (errno set).
bool sync_path(const std::string& path, int flags) {
  const int fd = ::open(path.c_str(), O_RDONLY | flags);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  return ::close(fd) == 0 && ok;
}

}  // namespace

void H5Writer::seal() {
  if (sealed_) return;
  require_open("seal", final_path_);
  if (open_appenders_ > 0)
    throw OutputError("HDF5 output: commit of '" + final_path_ + "' with " +
                      std::to_string(open_appenders_) + " unfinished appender(s)");
  if (H5Fflush(file_.get(), H5F_SCOPE_GLOBAL) < 0) fail("cannot flush", "/");
  if (file_.reset() < 0) fail("cannot close", "/");
  if (!sync_path(tmp_path_, 0))
    throw OutputError("cannot sync '" + tmp_path_ + "': " + std::strerror(errno));
  sealed_ = true;
}

void H5Writer::commit() {
  if (committed_) require_open("commit", final_path_);
  seal();
  std::error_code ec;
  std::filesystem::rename(tmp_path_, final_path_, ec);
  if (ec)
    throw OutputError("cannot rename '" + tmp_path_ + "' to '" + final_path_ +
                      "': " + ec.message());
  committed_ = true;
  const std::filesystem::path folder = std::filesystem::absolute(final_path_).parent_path();
  if (!sync_path(folder.string(), O_DIRECTORY))
    throw OutputError("cannot sync the folder of '" + final_path_ + "': " + std::strerror(errno));
}

template <class T>
H5Appender<T>::H5Appender(H5Writer& writer, const std::string& path, std::size_t columns,
                          const std::string& units)
    : writer_(&writer), path_(path), columns_(columns), width_(std::max<std::size_t>(columns, 1)) {
  writer.require_open("appender", path);
  writer.ensure_parent(path);
  int rank = columns == 0 ? 1 : 2;
  hsize_t dims[2] = {0, columns};
  hsize_t maxdims[2] = {H5S_UNLIMITED, columns};
  hsize_t chunk[2] = {kBlockRows, columns};
  H5Id space(H5Screate_simple(rank, dims, maxdims), H5Sclose);
  H5Id dcpl(H5Pcopy(writer.dcpl_.get()), H5Pclose);
  const T zero{};
  const hid_t mem = detail::h5_mem_type(&zero);
  if (!space.valid() || !dcpl.valid() || H5Pset_chunk(dcpl.get(), rank, chunk) < 0 ||
      !add_filters(dcpl.get()) || H5Pset_fill_value(dcpl.get(), mem, &zero) < 0 ||
      H5Pset_fill_time(dcpl.get(), H5D_FILL_TIME_ALLOC) < 0)
    writer.fail("cannot set up appendable dataset", path);
  dset_ = H5Id(H5Dcreate2(writer.file_.get(), path.c_str(), detail::h5_file_type(&zero),
                          space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
               H5Dclose);
  if (!dset_.valid()) writer.fail("cannot create dataset", path);
  writer.attr(path, "units", units);
  buffer_.resize(kBlockRows * width_);
  ++writer.open_appenders_;
}

template <class T>
H5Appender<T>::~H5Appender() {
  if (finished_) return;
  dset_.reset();
  --writer_->open_appenders_;
}

template <class T>
void H5Appender<T>::append(const T* row) {
  if (finished_) throw std::logic_error("HDF5 output: append to finished '" + path_ + "'");
  std::copy(row, row + width_, buffer_.begin() + static_cast<std::ptrdiff_t>(buffered_ * width_));
  if (++buffered_ == kBlockRows) flush_block();
}

template <class T>
void H5Appender<T>::flush_block() {
  if (buffered_ == 0) return;
  const int rank = columns_ == 0 ? 1 : 2;
  hsize_t extent[2] = {written_ + buffered_, columns_};
  hsize_t start[2] = {written_, 0};
  hsize_t count[2] = {buffered_, columns_};
  if (H5Dset_extent(dset_.get(), extent) < 0) writer_->fail("cannot extend dataset", path_);
  H5Id fspace(H5Dget_space(dset_.get()), H5Sclose);
  H5Id mspace(H5Screate_simple(rank, count, nullptr), H5Sclose);
  if (!fspace.valid() || !mspace.valid() ||
      H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, start, nullptr, count, nullptr) < 0 ||
      H5Dwrite(dset_.get(), detail::h5_mem_type(buffer_.data()), mspace.get(), fspace.get(),
               H5P_DEFAULT, buffer_.data()) < 0)
    writer_->fail("cannot append to dataset", path_);
  written_ += buffered_;
  buffered_ = 0;
}

template <class T>
void H5Appender<T>::finish() {
  if (finished_) return;
  writer_->require_open("finish", path_);
  flush_block();
  if (dset_.reset() < 0) writer_->fail("cannot close dataset", path_);
  buffer_ = {};
  finished_ = true;
  --writer_->open_appenders_;
}

template class H5Appender<double>;
template class H5Appender<std::int64_t>;

}  // namespace chute
