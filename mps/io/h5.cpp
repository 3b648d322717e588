#include "mps/io/h5.hpp"

#include <stdexcept>

namespace mps::h5 {
namespace {

[[noreturn]] void fail(const std::string& what) { throw std::runtime_error("error: " + what); }

std::string where(hid_t loc, const std::string& name) {
  char file[1024] = "?";
  H5Fget_name(loc, file, sizeof file);
  return std::string(file) + ": " + name;
}

template <class T> hid_t type_of();
template <> hid_t type_of<double>() { return H5T_NATIVE_DOUBLE; }
template <> hid_t type_of<std::int32_t>() { return H5T_NATIVE_INT32; }
template <> hid_t type_of<std::int64_t>() { return H5T_NATIVE_INT64; }
template <> hid_t type_of<std::uint8_t>() { return H5T_NATIVE_UINT8; }

struct Silence {  // HDF5 prints its own stack on errors; we report ours instead
  Silence() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
} silence;

template <class T>
void write_dims(hid_t loc, const std::string& name, const std::vector<T>& data, int rank, const hsize_t* dims) {
  Handle space(H5Screate_simple(rank, dims, nullptr), H5Sclose);
  Handle set(H5Dcreate2(loc, name.c_str(), type_of<T>(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
  if (set.get() < 0) fail(where(loc, name) + ": HDF5 could not create the dataset");
  if (!data.empty() && H5Dwrite(set.get(), type_of<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
    fail(where(loc, name) + ": HDF5 could not write the dataset");
}

}  // namespace

Handle create_file(const std::string& path) {
  const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (f < 0) fail(path + ": (write): HDF5 could not create the file");
  return {f, H5Fclose};
}

Handle open_file(const std::string& path) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) fail(path + ": (read): not a readable HDF5 file");
  return {f, H5Fclose};
}

Handle create_group(hid_t loc, const std::string& name) {
  const hid_t g = H5Gcreate2(loc, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) fail(where(loc, name) + ": HDF5 could not create the group");
  return {g, H5Gclose};
}

Handle open_group(hid_t loc, const std::string& name) {
  const hid_t g = H5Gopen2(loc, name.c_str(), H5P_DEFAULT);
  if (g < 0) fail(where(loc, name) + ": missing group");
  return {g, H5Gclose};
}

bool exists(hid_t loc, const std::string& name) { return H5Lexists(loc, name.c_str(), H5P_DEFAULT) > 0; }
bool has_attr(hid_t loc, const std::string& name) { return H5Aexists(loc, name.c_str()) > 0; }

template <class T>
void write(hid_t loc, const std::string& name, const std::vector<T>& data) {
  const hsize_t n = data.size();
  write_dims(loc, name, data, 1, &n);
}

void write_rows(hid_t loc, const std::string& name, const std::vector<double>& data, std::size_t columns) {
  if (columns == 0 || data.size() % columns != 0) fail(where(loc, name) + ": data not a whole number of rows");
  const hsize_t dims[2] = {data.size() / columns, columns};
  write_dims(loc, name, data, 2, dims);
}

template <class T>
std::vector<T> read(hid_t loc, const std::string& name) {
  Handle set(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (set.get() < 0) fail(where(loc, name) + ": missing dataset");
  Handle space(H5Dget_space(set.get()), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  std::vector<T> data(static_cast<std::size_t>(n));
  if (n > 0 && H5Dread(set.get(), type_of<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
    fail(where(loc, name) + ": HDF5 could not read the dataset");
  return data;
}

template void write(hid_t, const std::string&, const std::vector<double>&);
template void write(hid_t, const std::string&, const std::vector<std::int32_t>&);
template void write(hid_t, const std::string&, const std::vector<std::int64_t>&);
template void write(hid_t, const std::string&, const std::vector<std::uint8_t>&);
template std::vector<double> read(hid_t, const std::string&);
template std::vector<std::int32_t> read(hid_t, const std::string&);
template std::vector<std::int64_t> read(hid_t, const std::string&);
template std::vector<std::uint8_t> read(hid_t, const std::string&);

static void write_scalar_attr(hid_t loc, const std::string& name, hid_t type, const void* value) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle a(H5Acreate2(loc, name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (a.get() < 0 || H5Awrite(a.get(), type, value) < 0) fail(where(loc, name) + ": HDF5 could not write the attribute");
}

void write_attr(hid_t loc, const std::string& name, double value) { write_scalar_attr(loc, name, H5T_NATIVE_DOUBLE, &value); }
void write_attr(hid_t loc, const std::string& name, std::int64_t value) { write_scalar_attr(loc, name, H5T_NATIVE_INT64, &value); }
void write_attr(hid_t loc, const std::string& name, const std::string& value) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), value.size() + 1);
  H5Tset_strpad(type.get(), H5T_STR_NULLTERM);
  write_scalar_attr(loc, name, type.get(), value.c_str());
}

double read_attr_double(hid_t loc, const std::string& name) {
  Handle a(H5Aopen(loc, name.c_str(), H5P_DEFAULT), H5Aclose);
  double v = 0;
  if (a.get() < 0 || H5Aread(a.get(), H5T_NATIVE_DOUBLE, &v) < 0) fail(where(loc, name) + ": missing attribute");
  return v;
}
std::int64_t read_attr_int(hid_t loc, const std::string& name) {
  Handle a(H5Aopen(loc, name.c_str(), H5P_DEFAULT), H5Aclose);
  std::int64_t v = 0;
  if (a.get() < 0 || H5Aread(a.get(), H5T_NATIVE_INT64, &v) < 0) fail(where(loc, name) + ": missing attribute");
  return v;
}
std::string read_attr_string(hid_t loc, const std::string& name) {
  Handle a(H5Aopen(loc, name.c_str(), H5P_DEFAULT), H5Aclose);
  if (a.get() < 0) fail(where(loc, name) + ": missing attribute");
  Handle type(H5Aget_type(a.get()), H5Tclose);
  std::string s(H5Tget_size(type.get()), '\0');
  if (H5Aread(a.get(), type.get(), s.data()) < 0) fail(where(loc, name) + ": unreadable attribute");
  s.resize(s.find('\0') == std::string::npos ? s.size() : s.find('\0'));
  return s;
}

void external_link(hid_t loc, const std::string& name, const std::string& file, const std::string& object) {
  if (H5Lcreate_external(file.c_str(), object.c_str(), loc, name.c_str(), H5P_DEFAULT, H5P_DEFAULT) < 0)
    fail(where(loc, name) + ": HDF5 could not create the external link");
}

}  // namespace mps::h5
