// Every dataset and attribute of an HDF5 file by name ("/a/b", "/a/b@name"), as its type, shape
// and raw bytes (variable-length strings as their text): equal maps mean equal files bit for bit.
#pragma once
#include <hdf5.h>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace chute::test {

namespace h5c {

inline std::string shape_of(hid_t space) {
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(rank > 0 ? rank : 0);
  if (rank > 0) H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  std::string s = "[";
  for (hsize_t d : dims) s += std::to_string(d) + ",";
  return s + "]";
}

// Type class and size, shape, then the values: raw bytes, or the texts of variable strings.
template <class Read>
std::string value_of(hid_t type, hid_t space, Read&& read) {
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  std::string out = std::to_string(H5Tget_class(type)) + ":" + std::to_string(H5Tget_size(type)) +
                    ":" + shape_of(space) + ":";
  if (H5Tis_variable_str(type) > 0) {
    std::vector<char*> text(n);
    if (read(type, text.data()) < 0) throw std::runtime_error("cannot read strings");
    for (char* t : text) out += std::string(t != nullptr ? t : "") + '\0';
    H5Dvlen_reclaim(type, space, H5P_DEFAULT, text.data());
    return out;
  }
  if (H5Tget_class(type) == H5T_VLEN) {  // e.g. DIMENSION_LIST: the elements, not the pointers
    std::vector<hvl_t> v(n);
    if (read(type, v.data()) < 0) throw std::runtime_error("cannot read sequences");
    const hid_t base = H5Tget_super(type);
    const std::size_t size = H5Tget_size(base);
    H5Tclose(base);
    for (const hvl_t& x : v)
      out += std::to_string(x.len) + ":" + std::string(static_cast<const char*>(x.p), x.len * size);
    H5Dvlen_reclaim(type, space, H5P_DEFAULT, v.data());
    return out;
  }
  std::string bytes(static_cast<std::size_t>(n) * H5Tget_size(type), '\0');
  if (read(type, bytes.data()) < 0) throw std::runtime_error("cannot read values");
  return out + bytes;
}

inline herr_t add_attr(hid_t obj, const char* name, const H5A_info_t*, void* data) {
  auto& [prefix, out] =
      *static_cast<std::pair<std::string, std::map<std::string, std::string>*>*>(data);
  const hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  const hid_t type = H5Aget_type(a), space = H5Aget_space(a);
  (*out)[prefix + "@" + name] =
      value_of(type, space, [&](hid_t t, void* buf) { return H5Aread(a, t, buf); });
  H5Sclose(space);
  H5Tclose(type);
  H5Aclose(a);
  return 0;
}

inline void add_object(hid_t obj, const std::string& path,
                       std::map<std::string, std::string>& out) {
  std::pair<std::string, std::map<std::string, std::string>*> data{path, &out};
  H5Aiterate2(obj, H5_INDEX_NAME, H5_ITER_INC, nullptr, add_attr, &data);
  if (H5Iget_type(obj) == H5I_DATASET) {
    const hid_t type = H5Dget_type(obj), space = H5Dget_space(obj);
    out[path] = value_of(type, space, [&](hid_t t, void* buf) {
      return H5Dread(obj, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf);
    });
    H5Sclose(space);
    H5Tclose(type);
    return;
  }
  H5G_info_t info;
  H5Gget_info(obj, &info);
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    char name[1024];
    H5Lget_name_by_idx(obj, ".", H5_INDEX_NAME, H5_ITER_INC, k, name, sizeof name, H5P_DEFAULT);
    const hid_t child = H5Oopen(obj, name, H5P_DEFAULT);
    add_object(child, (path == "/" ? "" : path) + "/" + name, out);
    H5Oclose(child);
  }
}

}  // namespace h5c

inline std::map<std::string, std::string> h5_contents(const std::string& file) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error("cannot open " + file);
  std::map<std::string, std::string> out;
  const hid_t root = H5Oopen(f, "/", H5P_DEFAULT);
  h5c::add_object(root, "/", out);
  H5Oclose(root);
  H5Fclose(f);
  return out;
}

}  // namespace chute::test
