#pragma once
// Thin RAII helpers over the HDF5 C API (Debian's libhdf5-dev): files, groups, 1-D and 2-D datasets and
// scalar attributes. Every failure throws with the file and the object's name.
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace mps::h5 {

class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept { std::swap(id_, o.id_); std::swap(close_, o.close_); return *this; }
  Handle(const Handle&) = delete;
  ~Handle() { if (id_ >= 0 && close_) close_(id_); }
  hid_t get() const { return id_; }
 private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

Handle create_file(const std::string& path);
Handle open_file(const std::string& path);  // read-only
Handle create_group(hid_t loc, const std::string& name);
Handle open_group(hid_t loc, const std::string& name);
bool exists(hid_t loc, const std::string& name);
bool has_attr(hid_t loc, const std::string& name);

template <class T> void write(hid_t loc, const std::string& name, const std::vector<T>& data);
template <class T> std::vector<T> read(hid_t loc, const std::string& name);
/// A rows x columns dataset from row-major data (data.size() a multiple of columns).
void write_rows(hid_t loc, const std::string& name, const std::vector<double>& data, std::size_t columns);

void write_attr(hid_t loc, const std::string& name, double value);
void write_attr(hid_t loc, const std::string& name, std::int64_t value);
void write_attr(hid_t loc, const std::string& name, const std::string& value);
double read_attr_double(hid_t loc, const std::string& name);
std::int64_t read_attr_int(hid_t loc, const std::string& name);
std::string read_attr_string(hid_t loc, const std::string& name);

void external_link(hid_t loc, const std::string& name, const std::string& file, const std::string& object);

}  // namespace mps::h5
