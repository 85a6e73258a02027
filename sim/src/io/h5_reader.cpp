// HDF5 reading helpers: open read-only, check the object and its type class, read, close.
// Contract: every failure becomes InputError naming the file and the object path.
#include "io/h5_reader.hpp"

#include <cstring>
#include <filesystem>
#include <system_error>
#include <utility>

namespace chute {
namespace {

using detail::H5Id;

enum class Kind { floating, signed_int, unsigned_int };

[[noreturn]] void bad(const std::string& file, const std::string& what) {
  std::string why = detail::h5_error_detail();
  throw InputError(file + ": " + what + (why.empty() ? "" : " (" + why + ")"));
}

H5Id open_file(const std::string& file) {
  detail::quiet_hdf5();
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw InputError(file + ": no such file");
  if (H5Fis_hdf5(file.c_str()) <= 0) {
    detail::h5_error_detail();
    throw InputError(file + ": not an HDF5 file");
  }
  H5Id f(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!f.valid()) bad(file, "cannot open HDF5 file");
  return f;
}

// Every link on the way must exist before H5Oexists_by_name may be asked.
bool exists_in(hid_t f, const std::string& path) {
  std::size_t pos = 1;
  while (pos < path.size()) {
    std::size_t next = path.find('/', pos);
    std::string prefix = path.substr(0, next);
    if (!prefix.empty() && prefix.back() != '/' && H5Lexists(f, prefix.c_str(), H5P_DEFAULT) <= 0) {
      detail::h5_error_detail();
      return false;
    }
    if (next == std::string::npos) break;
    pos = next + 1;
  }
  htri_t found = H5Oexists_by_name(f, path.empty() ? "/" : path.c_str(), H5P_DEFAULT);
  detail::h5_error_detail();
  return found > 0;
}

void require_object(hid_t f, const std::string& file, const std::string& path) {
  if (!exists_in(f, path)) throw InputError(file + ": no object '" + path + "'");
}

void check_type(hid_t type, Kind kind, const std::string& file, const std::string& what) {
  H5T_class_t cls = H5Tget_class(type);
  bool is_unsigned = H5Tget_sign(type) == H5T_SGN_NONE;
  bool ok = kind == Kind::floating ? cls == H5T_FLOAT
            : kind == Kind::unsigned_int
                ? cls == H5T_INTEGER && is_unsigned
                : cls == H5T_INTEGER && !(is_unsigned && H5Tget_size(type) >= 8);
  const char* wanted = kind == Kind::floating     ? "floating point"
                       : kind == Kind::signed_int ? "signed 64-bit integer"
                                                  : "unsigned integer";
  if (!ok) throw InputError(file + ": " + what + " is not " + wanted + " data");
}

template <class T>
std::vector<T> read_dataset(hid_t f, const std::string& file, const std::string& path,
                            std::vector<hsize_t>* dims, Kind kind) {
  require_object(f, file, path);
  H5Id d(H5Dopen2(f, path.c_str(), H5P_DEFAULT), H5Dclose);
  if (!d.valid()) bad(file, "'" + path + "' is not a dataset");
  H5Id type(H5Dget_type(d.get()), H5Tclose);
  H5Id space(H5Dget_space(d.get()), H5Sclose);
  if (!type.valid() || !space.valid()) bad(file, "cannot inspect '" + path + "'");
  check_type(type.get(), kind, file, "'" + path + "'");
  int rank = H5Sget_simple_extent_ndims(space.get());
  hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (rank < 0 || n < 0) bad(file, "cannot inspect '" + path + "'");
  std::vector<hsize_t> shape(static_cast<std::size_t>(rank));
  if (rank > 0 && H5Sget_simple_extent_dims(space.get(), shape.data(), nullptr) < 0)
    bad(file, "cannot inspect '" + path + "'");
  std::vector<T> out(static_cast<std::size_t>(n));
  if (n > 0 && H5Dread(d.get(), detail::h5_mem_type(out.data()), H5S_ALL, H5S_ALL, H5P_DEFAULT,
                       out.data()) < 0)
    bad(file, "cannot read '" + path + "'");
  if (dims != nullptr) *dims = shape;
  return out;
}

H5Id open_attr(hid_t f, const std::string& file, const std::string& object,
               const std::string& name) {
  require_object(f, file, object);
  if (H5Aexists_by_name(f, object.c_str(), name.c_str(), H5P_DEFAULT) <= 0) {
    detail::h5_error_detail();
    throw InputError(file + ": '" + object + "' has no attribute '" + name + "'");
  }
  H5Id a(H5Aopen_by_name(f, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!a.valid()) bad(file, "cannot open attribute '" + object + "@" + name + "'");
  return a;
}

template <class T>
std::vector<T> read_attr_values(hid_t f, const std::string& file, const std::string& object,
                                const std::string& name, Kind kind) {
  H5Id a = open_attr(f, file, object, name);
  std::string what = "attribute '" + object + "@" + name + "'";
  H5Id type(H5Aget_type(a.get()), H5Tclose);
  H5Id space(H5Aget_space(a.get()), H5Sclose);
  if (!type.valid() || !space.valid()) bad(file, "cannot inspect " + what);
  check_type(type.get(), kind, file, what);
  hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n < 0) bad(file, "cannot inspect " + what);
  std::vector<T> out(static_cast<std::size_t>(n));
  if (n > 0 && H5Aread(a.get(), detail::h5_mem_type(out.data()), out.data()) < 0)
    bad(file, "cannot read " + what);
  return out;
}

template <class T>
T read_attr_scalar(hid_t f, const std::string& file, const std::string& object,
                   const std::string& name, Kind kind) {
  std::vector<T> v = read_attr_values<T>(f, file, object, name, kind);
  if (v.size() != 1)
    throw InputError(file + ": attribute '" + object + "@" + name + "' is not a scalar");
  return v[0];
}

template <class T>
void fill_dataset(hid_t f, const std::string& file, const std::string& path, std::vector<T>& out,
                  Kind kind) {
  std::vector<T> v = read_dataset<T>(f, file, path, nullptr, kind);
  if (v.size() != out.size())
    throw InputError(file + ": '" + path + "' has " + std::to_string(v.size()) +
                     " values, expected " + std::to_string(out.size()));
  out = std::move(v);
}

}  // namespace

H5Reader::H5Reader(std::string file) : file_(std::move(file)), f_(open_file(file_)) {}

std::vector<double> H5Reader::doubles(const std::string& path, std::vector<hsize_t>* dims) const {
  return read_dataset<double>(f_.get(), file_, path, dims, Kind::floating);
}

std::vector<std::int64_t> H5Reader::int64s(const std::string& path,
                                           std::vector<hsize_t>* dims) const {
  return read_dataset<std::int64_t>(f_.get(), file_, path, dims, Kind::signed_int);
}

std::vector<std::uint64_t> H5Reader::uint64s(const std::string& path,
                                             std::vector<hsize_t>* dims) const {
  return read_dataset<std::uint64_t>(f_.get(), file_, path, dims, Kind::unsigned_int);
}

void H5Reader::fill(const std::string& path, std::vector<double>& out) const {
  fill_dataset(f_.get(), file_, path, out, Kind::floating);
}

void H5Reader::fill(const std::string& path, std::vector<std::int64_t>& out) const {
  fill_dataset(f_.get(), file_, path, out, Kind::signed_int);
}

void H5Reader::fill(const std::string& path, std::vector<std::uint64_t>& out) const {
  fill_dataset(f_.get(), file_, path, out, Kind::unsigned_int);
}

std::string H5Reader::attr_string(const std::string& object, const std::string& name) const {
  H5Id a = open_attr(f_.get(), file_, object, name);
  std::string what = "attribute '" + object + "@" + name + "'";
  H5Id type(H5Aget_type(a.get()), H5Tclose);
  H5Id space(H5Aget_space(a.get()), H5Sclose);
  if (!type.valid() || !space.valid()) bad(file_, "cannot inspect " + what);
  if (H5Tget_class(type.get()) != H5T_STRING || H5Sget_simple_extent_npoints(space.get()) != 1)
    throw InputError(file_ + ": " + what + " is not a single string");
  if (H5Tis_variable_str(type.get()) > 0) {
    char* text = nullptr;
    if (H5Aread(a.get(), type.get(), &text) < 0) bad(file_, "cannot read " + what);
    std::string out = text != nullptr ? text : "";
    H5free_memory(text);
    return out;
  }
  std::string out(H5Tget_size(type.get()), '\0');
  if (H5Aread(a.get(), type.get(), out.data()) < 0) bad(file_, "cannot read " + what);
  if (H5Tget_strpad(type.get()) == H5T_STR_SPACEPAD)
    out.erase(out.find_last_not_of(' ') + 1);
  else
    out.resize(std::strlen(out.c_str()));
  return out;
}

double H5Reader::attr_double(const std::string& object, const std::string& name) const {
  return read_attr_scalar<double>(f_.get(), file_, object, name, Kind::floating);
}

std::int64_t H5Reader::attr_int64(const std::string& object, const std::string& name) const {
  return read_attr_scalar<std::int64_t>(f_.get(), file_, object, name, Kind::signed_int);
}

std::uint64_t H5Reader::attr_uint64(const std::string& object, const std::string& name) const {
  return read_attr_scalar<std::uint64_t>(f_.get(), file_, object, name, Kind::unsigned_int);
}

std::vector<double> H5Reader::attr_doubles(const std::string& object,
                                           const std::string& name) const {
  return read_attr_values<double>(f_.get(), file_, object, name, Kind::floating);
}

bool H5Reader::has_object(const std::string& path) const { return exists_in(f_.get(), path); }

bool H5Reader::has_attr(const std::string& object, const std::string& name) const {
  if (!exists_in(f_.get(), object)) return false;
  htri_t found = H5Aexists_by_name(f_.get(), object.c_str(), name.c_str(), H5P_DEFAULT);
  detail::h5_error_detail();
  return found > 0;
}

std::vector<double> read_doubles(const std::string& file, const std::string& path,
                                 std::vector<hsize_t>* dims) {
  return H5Reader(file).doubles(path, dims);
}

std::vector<std::int64_t> read_int64s(const std::string& file, const std::string& path,
                                      std::vector<hsize_t>* dims) {
  return H5Reader(file).int64s(path, dims);
}

std::vector<std::uint64_t> read_uint64s(const std::string& file, const std::string& path,
                                        std::vector<hsize_t>* dims) {
  return H5Reader(file).uint64s(path, dims);
}

std::string read_attr_string(const std::string& file, const std::string& object,
                             const std::string& name) {
  return H5Reader(file).attr_string(object, name);
}

double read_attr_double(const std::string& file, const std::string& object,
                        const std::string& name) {
  return H5Reader(file).attr_double(object, name);
}

std::int64_t read_attr_int64(const std::string& file, const std::string& object,
                             const std::string& name) {
  return H5Reader(file).attr_int64(object, name);
}

std::uint64_t read_attr_uint64(const std::string& file, const std::string& object,
                               const std::string& name) {
  return H5Reader(file).attr_uint64(object, name);
}

std::vector<double> read_attr_doubles(const std::string& file, const std::string& object,
                                      const std::string& name) {
  return H5Reader(file).attr_doubles(object, name);
}

bool has_object(const std::string& file, const std::string& path) {
  return H5Reader(file).has_object(path);
}

bool has_attr(const std::string& file, const std::string& object, const std::string& name) {
  return H5Reader(file).has_attr(object, name);
}

}  // namespace chute
