// Minimal HDF5 reading helpers for tests and --resume: each call opens the file read-only.
// Contract: a missing file, a non-HDF5 file, a missing object or a wrong type throws InputError.
#pragma once
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

#include "io/scene.hpp"

namespace chute {

// Dataset contents in row-major order; *dims receives the shape when given.
std::vector<double> read_doubles(const std::string& file, const std::string& path,
                                 std::vector<hsize_t>* dims = nullptr);
std::vector<std::int64_t> read_int64s(const std::string& file, const std::string& path,
                                      std::vector<hsize_t>* dims = nullptr);
std::vector<std::uint64_t> read_uint64s(const std::string& file, const std::string& path,
                                        std::vector<hsize_t>* dims = nullptr);

// Scalar (or one-element) attributes of a group or dataset ("/" = root).
std::string read_attr_string(const std::string& file, const std::string& object,
                             const std::string& name);
double read_attr_double(const std::string& file, const std::string& object,
                        const std::string& name);
std::int64_t read_attr_int64(const std::string& file, const std::string& object,
                             const std::string& name);
std::uint64_t read_attr_uint64(const std::string& file, const std::string& object,
                               const std::string& name);
std::vector<double> read_attr_doubles(const std::string& file, const std::string& object,
                                      const std::string& name);

// Whether a group or dataset exists at path (false for a dangling link).
bool has_object(const std::string& file, const std::string& path);
bool has_attr(const std::string& file, const std::string& object, const std::string& name);

}  // namespace chute
