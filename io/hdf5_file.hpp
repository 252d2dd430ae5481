#pragma once
// Small RAII layer over the HDF5 C API for the I/O code: every handle closes itself, every
// failing call becomes a std::runtime_error naming the file, the operation and HDF5's own
// reason, and HDF5's automatic error-stack printing is switched off.
#include <hdf5.h>

#include <cstdlib>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace fluidize::h5 {

// Called at the start of every operation: HDF5 keeps the setting per thread in thread-safe builds.
inline void silence_error_printing() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

namespace detail {
inline herr_t take_innermost_message(unsigned depth, const H5E_error2_t* error, void* out) {
  if (depth == 0 && error->desc != nullptr) *static_cast<std::string*>(out) = error->desc;
  return 0;
}
}  // namespace detail

// HDF5's description of the most recent failure (innermost first), then the stack is cleared.
inline std::string last_error_reason() {
  std::string reason;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, detail::take_innermost_message, &reason);
  H5Eclear2(H5E_DEFAULT);
  return reason;
}

[[noreturn]] inline void fail(const std::string& file, const std::string& what) {
  const std::string reason = last_error_reason();
  throw std::runtime_error("HDF5 file '" + file + "': " + what + (reason.empty() ? "" : " (" + reason + ")"));
}

inline hid_t check_id(hid_t id, const std::string& file, const std::string& what) {
  if (id < 0) fail(file, what);
  return id;
}
inline void check(herr_t status, const std::string& file, const std::string& what) {
  if (status < 0) fail(file, what);
}

// Owns one HDF5 identifier and closes it with the matching H5?close.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) noexcept : id_(id), closer_(closer) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, H5I_INVALID_HID)), closer_(other.closer_) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, H5I_INVALID_HID);
      closer_ = other.closer_;
    }
    return *this;
  }
  ~Handle() { reset(); }

  hid_t get() const { return id_; }
  // Closes now and reports failure: closing a file is when HDF5 flushes it, so it can fail.
  herr_t close() {
    const herr_t status = id_ >= 0 ? closer_(id_) : 0;
    id_ = H5I_INVALID_HID;
    return status;
  }

 private:
  void reset() noexcept {
    if (id_ >= 0) closer_(id_);
    id_ = H5I_INVALID_HID;
  }
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

// Memory and file types of the element types we store. File types are fixed little-endian
// IEEE/two's complement, so a file means the same on every machine and doubles round-trip bitwise.
template <class T>
struct ElementType;
template <>
struct ElementType<double> {
  static hid_t memory() { return H5T_NATIVE_DOUBLE; }
  static hid_t file() { return H5T_IEEE_F64LE; }
  static constexpr H5T_class_t type_class = H5T_FLOAT;
  static constexpr const char* description = "reals";
};
template <>
struct ElementType<long long> {
  static hid_t memory() { return H5T_NATIVE_LLONG; }
  static hid_t file() { return H5T_STD_I64LE; }
  static constexpr H5T_class_t type_class = H5T_INTEGER;
  static constexpr const char* description = "integers";
};
template <>
struct ElementType<int> {
  static hid_t memory() { return H5T_NATIVE_INT; }
  static hid_t file() { return H5T_STD_I32LE; }
  static constexpr H5T_class_t type_class = H5T_INTEGER;
  static constexpr const char* description = "integers";
};

namespace detail {
inline herr_t collect_attribute_name(hid_t, const char* name, const H5A_info_t*, void* out) {
  try {
    static_cast<std::vector<std::string>*>(out)->emplace_back(name);
    return 0;
  } catch (...) {  // an exception must not unwind through HDF5's C frames
    return -1;
  }
}

// A fixed-length string type of n bytes whose last byte is a terminator we add ourselves, so
// any byte content (embedded NULs included) and the empty string survive a round trip.
inline Handle text_type(std::size_t bytes, const std::string& file) {
  Handle type(check_id(H5Tcopy(H5T_C_S1), file, "copying the string type"), H5Tclose);
  check(H5Tset_size(type.get(), bytes + 1), file, "sizing a string type");
  check(H5Tset_strpad(type.get(), H5T_STR_NULLTERM), file, "setting string padding");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), file, "setting string character set");
  return type;
}
}  // namespace detail

// An open file or group. It remembers the file name so that every error can name it.
class Node {
 public:
  Node(Handle handle, std::string file) : handle_(std::move(handle)), file_(std::move(file)) {}

  hid_t id() const { return handle_.get(); }
  const std::string& file() const { return file_; }

  // Closes now, reporting a failed flush instead of losing it in a destructor.
  void close() { check(handle_.close(), file_, "closing"); }

  bool has_child(const std::string& name) const {
    const htri_t exists = H5Lexists(id(), name.c_str(), H5P_DEFAULT);
    check(exists, file_, "looking up '" + name + "'");
    return exists > 0;
  }
  bool has_attribute(const std::string& name) const {
    const htri_t exists = H5Aexists(id(), name.c_str());
    check(exists, file_, "looking up attribute '" + name + "'");
    return exists > 0;
  }

  Node create_group(const std::string& name) const {
    return {Handle(check_id(H5Gcreate2(id(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), file_,
                            "creating group '" + name + "'"),
                   H5Gclose),
            file_};
  }
  Node open_group(const std::string& name) const {
    if (!has_child(name)) throw std::runtime_error("HDF5 file '" + file_ + "': no group '" + name + "'");
    return {Handle(check_id(H5Gopen2(id(), name.c_str(), H5P_DEFAULT), file_, "opening group '" + name + "'"),
                   H5Gclose),
            file_};
  }

  // Names of the links (datasets, groups) directly below this node, in name order.
  std::vector<std::string> child_names() const {
    H5G_info_t info;
    check(H5Gget_info(id(), &info), file_, "listing a group");
    std::vector<std::string> names;
    const auto name_at = [this](hsize_t k, char* buffer, std::size_t size) {
      const ssize_t length = H5Lget_name_by_idx(id(), ".", H5_INDEX_NAME, H5_ITER_INC, k, buffer, size, H5P_DEFAULT);
      if (length < 0) fail(file_, "reading a link name");
      return static_cast<std::size_t>(length);
    };
    for (hsize_t k = 0; k < info.nlinks; ++k) {
      std::string name(name_at(k, nullptr, 0) + 1, '\0');
      name.resize(name_at(k, name.data(), name.size()));
      names.push_back(std::move(name));
    }
    return names;
  }
  std::vector<std::string> attribute_names() const {
    std::vector<std::string> names;
    hsize_t position = 0;
    check(H5Aiterate2(id(), H5_INDEX_NAME, H5_ITER_INC, &position, detail::collect_attribute_name, &names), file_,
          "listing attributes");
    return names;
  }

  // A dataset of the given shape; data holds the product of dims elements, row-major.
  template <class T>
  void write_dataset(const std::string& name, const std::vector<hsize_t>& dims, const T* data) const {
    const std::string what = "dataset '" + name + "'";
    Handle space(check_id(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), file_,
                          "creating the dataspace of " + what),
                 H5Sclose);
    Handle dataset(check_id(H5Dcreate2(id(), name.c_str(), ElementType<T>::file(), space.get(), H5P_DEFAULT,
                                       H5P_DEFAULT, H5P_DEFAULT),
                            file_, "creating " + what),
                   H5Dclose);
    if (H5Sget_simple_extent_npoints(space.get()) > 0) {
      check(H5Dwrite(dataset.get(), ElementType<T>::memory(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data), file_,
            "writing " + what);
    }
    check(dataset.close(), file_, "closing " + what);
  }
  template <class T>
  void write_dataset(const std::string& name, const std::vector<T>& values) const {
    write_dataset(name, {static_cast<hsize_t>(values.size())}, values.data());
  }

  // Reads a whole dataset; its elements must be of T's kind (reals or integers).
  template <class T>
  std::vector<T> read_dataset(const std::string& name, std::vector<hsize_t>* dims_out = nullptr) const {
    const std::string what = "dataset '" + name + "'";
    if (!has_child(name)) throw std::runtime_error("HDF5 file '" + file_ + "': no " + what);
    Handle dataset(check_id(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), file_, "opening " + what), H5Dclose);
    Handle type(check_id(H5Dget_type(dataset.get()), file_, "reading the type of " + what), H5Tclose);
    if (H5Tget_class(type.get()) != ElementType<T>::type_class) {
      throw std::runtime_error("HDF5 file '" + file_ + "': " + what + " does not hold " +
                               ElementType<T>::description);
    }
    Handle space(check_id(H5Dget_space(dataset.get()), file_, "reading the shape of " + what), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    check(rank, file_, "reading the rank of " + what);
    std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
    check(H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr), file_, "reading the shape of " + what);
    const hssize_t count = H5Sget_simple_extent_npoints(space.get());
    if (count < 0) fail(file_, "reading the size of " + what);
    std::vector<T> values(static_cast<std::size_t>(count));
    if (count > 0) {
      check(H5Dread(dataset.get(), ElementType<T>::memory(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), file_,
            "reading " + what);
    }
    if (dims_out != nullptr) *dims_out = std::move(dims);
    return values;
  }

  template <class T>
  void write_attribute(const std::string& name, T value) const {
    write_attribute_bytes(name, ElementType<T>::file(), ElementType<T>::memory(), &value);
  }
  void write_text_attribute(const std::string& name, const std::string& text) const {
    const Handle type = detail::text_type(text.size(), file_);
    std::string terminated = text;
    terminated.push_back('\0');
    write_attribute_bytes(name, type.get(), type.get(), terminated.data());
  }

  template <class T>
  T read_attribute(const std::string& name) const {
    T value{};
    Handle attribute = open_scalar_attribute(name, ElementType<T>::type_class, ElementType<T>::description);
    check(H5Aread(attribute.get(), ElementType<T>::memory(), &value), file_, "reading attribute '" + name + "'");
    return value;
  }
  std::string read_text_attribute(const std::string& name) const {
    const Handle attribute = open_scalar_attribute(name, H5T_STRING, "text");
    const Handle type(check_id(H5Aget_type(attribute.get()), file_, "reading the type of attribute '" + name + "'"),
                      H5Tclose);
    const htri_t variable = H5Tis_variable_str(type.get());
    check(variable, file_, "inspecting attribute '" + name + "'");
    if (variable > 0) {
      throw std::runtime_error("HDF5 file '" + file_ + "': attribute '" + name + "' is a variable-length string");
    }
    const std::size_t bytes = H5Tget_size(type.get());
    if (bytes == 0) fail(file_, "reading the size of attribute '" + name + "'");
    // Read in the stored type itself: no conversion, so every byte comes back as written.
    std::string text(bytes, '\0');
    check(H5Aread(attribute.get(), type.get(), text.data()), file_, "reading attribute '" + name + "'");
    text.pop_back();  // the terminator write_attribute added
    return text;
  }

 private:
  void write_attribute_bytes(const std::string& name, hid_t file_type, hid_t memory_type, const void* data) const {
    const std::string what = "attribute '" + name + "'";
    Handle space(check_id(H5Screate(H5S_SCALAR), file_, "creating the dataspace of " + what), H5Sclose);
    Handle attribute(check_id(H5Acreate2(id(), name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT), file_,
                              "creating " + what),
                     H5Aclose);
    check(H5Awrite(attribute.get(), memory_type, data), file_, "writing " + what);
    check(attribute.close(), file_, "closing " + what);
  }

  Handle open_scalar_attribute(const std::string& name, H5T_class_t expected, const char* description) const {
    const std::string what = "attribute '" + name + "'";
    if (!has_attribute(name)) throw std::runtime_error("HDF5 file '" + file_ + "': no " + what);
    Handle attribute(check_id(H5Aopen(id(), name.c_str(), H5P_DEFAULT), file_, "opening " + what), H5Aclose);
    Handle type(check_id(H5Aget_type(attribute.get()), file_, "reading the type of " + what), H5Tclose);
    Handle space(check_id(H5Aget_space(attribute.get()), file_, "reading the shape of " + what), H5Sclose);
    if (H5Tget_class(type.get()) != expected || H5Sget_simple_extent_npoints(space.get()) != 1) {
      throw std::runtime_error("HDF5 file '" + file_ + "': " + what + " is not a single value of " + description);
    }
    return attribute;
  }

  Handle handle_;
  std::string file_;
};

namespace detail {
// The core driver's buffer, kept when HDF5 closes the file (file image callbacks) so that the
// bytes are those of a finished file: H5Fget_file_image of a still open 1.8-format file gives a
// superblock whose checksum does not match (HDF5 1.10).
struct ImageBuffer {
  void* bytes = nullptr;
  std::size_t size = 0;
};
inline void* image_malloc(std::size_t size, H5FD_file_image_op_t, void* u) {
  auto* b = static_cast<ImageBuffer*>(u);
  b->bytes = std::malloc(size);
  b->size = b->bytes ? size : 0;
  return b->bytes;
}
inline void* image_memcpy(void* to, const void* from, std::size_t size, H5FD_file_image_op_t, void*) {
  return std::memcpy(to, from, size);
}
inline void* image_realloc(void* p, std::size_t size, H5FD_file_image_op_t, void* u) {
  auto* b = static_cast<ImageBuffer*>(u);
  void* grown = std::realloc(p, size);
  if (grown) b->bytes = grown, b->size = size;
  return grown;
}
inline herr_t image_free(void* p, H5FD_file_image_op_t op, void* u) {
  auto* b = static_cast<ImageBuffer*>(u);
  if (op == H5FD_FILE_IMAGE_OP_FILE_CLOSE && p == b->bytes) return 0;  // kept for FileInMemory::finish
  if (p == b->bytes) b->bytes = nullptr, b->size = 0;
  std::free(p);
  return 0;
}
inline void* image_udata_copy(void* u) { return u; }
inline herr_t image_udata_free(void*) { return 0; }
}  // namespace detail

// A new file in the 1.8+ format (attributes over 64 KiB, long text, need it), built in memory by
// HDF5's core driver without a backing store: the library never writes to disk, so a full disk
// shows in the caller's checked write of finish()'s bytes (io/file_write.hpp), not in a failed
// close, after which HDF5 1.10 could crash at exit. `path` names the file in messages.
class FileInMemory {
 public:
  explicit FileInMemory(const std::string& path)
      : buffer_(std::make_unique<detail::ImageBuffer>()), root_(create(path, buffer_.get())) {}
  FileInMemory(const FileInMemory&) = delete;
  FileInMemory& operator=(const FileInMemory&) = delete;
  // Closed before the buffer is freed: the close still writes into it.
  ~FileInMemory() {
    try {
      root_.close();
    } catch (const std::exception&) {  // an error path already: the file is abandoned
    }
    std::free(buffer_->bytes);
  }

  Node& root() { return root_; }
  // Closes the file, which HDF5 finishes in memory, and returns its bytes (padded with zeros to
  // the driver's allocation increment, which readers ignore).
  std::string finish() {
    root_.close();
    std::string bytes(static_cast<const char*>(buffer_->bytes), buffer_->size);
    std::free(buffer_->bytes);
    buffer_->bytes = nullptr;
    return bytes;
  }

 private:
  static Node create(const std::string& path, detail::ImageBuffer* buffer) {
    silence_error_printing();
    Handle access(check_id(H5Pcreate(H5P_FILE_ACCESS), path, "creating file access properties"), H5Pclose);
    check(H5Pset_libver_bounds(access.get(), H5F_LIBVER_V18, H5F_LIBVER_LATEST), path, "selecting the file format");
    check(H5Pset_fapl_core(access.get(), 4096, 0), path, "selecting the in-memory driver");
    H5FD_file_image_callbacks_t callbacks = {detail::image_malloc,     detail::image_memcpy,
                                             detail::image_realloc,    detail::image_free,
                                             detail::image_udata_copy, detail::image_udata_free,
                                             buffer};
    check(H5Pset_file_image_callbacks(access.get(), &callbacks), path, "setting the file image callbacks");
    // Under a name no file has: the core driver reads an existing file of its name into memory
    // first, even to truncate it, and that image would leak through the callbacks.
    const std::string name = path + ".in-memory";
    return {Handle(check_id(H5Fcreate(name.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()), path, "creating"),
                   H5Fclose),
            path};
  }

  std::unique_ptr<detail::ImageBuffer> buffer_;
  Node root_;
};

// Opens an existing file read-only, saying whether it is missing or not HDF5 at all.
inline Node open_file_read(const std::string& path) {
  silence_error_printing();
  const htri_t is_hdf5 = H5Fis_hdf5(path.c_str());
  if (is_hdf5 == 0) throw std::runtime_error("'" + path + "' is not an HDF5 file");
  check(is_hdf5, path, "opening (missing or unreadable?)");
  return {Handle(check_id(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), path, "opening"), H5Fclose), path};
}

}  // namespace fluidize::h5
