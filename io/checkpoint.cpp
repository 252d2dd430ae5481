#include "io/checkpoint.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "io/file_write.hpp"
#include "io/hdf5_file.hpp"

namespace fluidize {
namespace {

constexpr const char* format_name = "fluidize-checkpoint";
constexpr long long format_version = 1;

// One group per map, so that the same key may appear in several maps.
constexpr const char* real_attributes_group = "real_attributes";
constexpr const char* int_attributes_group = "int_attributes";
constexpr const char* text_attributes_group = "text_attributes";
constexpr const char* real_arrays_group = "real_arrays";
constexpr const char* int_arrays_group = "int_arrays";

void require_valid_name(const std::string& name, const char* kind) {
  if (name.empty() || name == "." || name.find('/') != std::string::npos) {
    throw std::invalid_argument(std::string("checkpoint: invalid ") + kind + " name '" + name +
                                "' (must be non-empty, without '/', not \".\")");
  }
}

// The file's bytes, built in memory.
std::string file_contents(const std::string& path, const Checkpoint& checkpoint) {
  h5::FileInMemory image(path);
  h5::Node& file = image.root();
  file.write_text_attribute("format", format_name);
  file.write_attribute("format_version", format_version);
  {
    const h5::Node group = file.create_group(real_attributes_group);
    for (const auto& [name, value] : checkpoint.real_attributes) {
      require_valid_name(name, "attribute");
      group.write_attribute(name, value);
    }
  }
  {
    const h5::Node group = file.create_group(int_attributes_group);
    for (const auto& [name, value] : checkpoint.int_attributes) {
      require_valid_name(name, "attribute");
      group.write_attribute(name, value);
    }
  }
  {
    const h5::Node group = file.create_group(text_attributes_group);
    for (const auto& [name, value] : checkpoint.text_attributes) {
      require_valid_name(name, "attribute");
      group.write_text_attribute(name, value);
    }
  }
  {
    const h5::Node group = file.create_group(real_arrays_group);
    for (const auto& [name, values] : checkpoint.real_arrays) {
      require_valid_name(name, "array");
      group.write_dataset(name, values);
    }
  }
  {
    const h5::Node group = file.create_group(int_arrays_group);
    for (const auto& [name, values] : checkpoint.int_arrays) {
      require_valid_name(name, "array");
      group.write_dataset(name, values);
    }
  }
  return image.finish();
}

template <class T>
void read_attributes(const h5::Node& file, const char* group_name, std::map<std::string, T>& out) {
  const h5::Node group = file.open_group(group_name);
  for (const std::string& name : group.attribute_names()) out[name] = group.read_attribute<T>(name);
}

template <class T>
void read_arrays(const h5::Node& file, const char* group_name, std::map<std::string, std::vector<T>>& out) {
  const h5::Node group = file.open_group(group_name);
  for (const std::string& name : group.child_names()) {
    std::vector<hsize_t> dims;
    out[name] = group.read_dataset<T>(name, &dims);
    if (dims.size() != 1) {
      throw std::runtime_error("checkpoint '" + file.file() + "': array '" + name + "' is not one-dimensional");
    }
  }
}

}  // namespace

// Synced to disk before the rename: a power cut after it must not leave an empty checkpoint.
void write_checkpoint(const std::string& path, const Checkpoint& checkpoint) {
  write_file_atomically(path, file_contents(path, checkpoint), /*sync=*/true);
}

Checkpoint read_checkpoint(const std::string& path) {
  std::error_code ignored;
  if (!std::filesystem::exists(path, ignored)) {
    throw std::runtime_error("checkpoint '" + path + "': file does not exist");
  }
  try {
    const h5::Node file = h5::open_file_read(path);
    if (!file.has_attribute("format") || file.read_text_attribute("format") != format_name) {
      throw std::runtime_error("not a Fluidize checkpoint (its 'format' attribute is not '" + std::string(format_name) +
                               "')");
    }
    const long long version = file.read_attribute<long long>("format_version");
    if (version != format_version) {
      throw std::runtime_error("checkpoint format version " + std::to_string(version) + ", this build reads " +
                               std::to_string(format_version));
    }
    Checkpoint checkpoint;
    read_attributes(file, real_attributes_group, checkpoint.real_attributes);
    read_attributes(file, int_attributes_group, checkpoint.int_attributes);
    read_arrays(file, real_arrays_group, checkpoint.real_arrays);
    read_arrays(file, int_arrays_group, checkpoint.int_arrays);
    const h5::Node text = file.open_group(text_attributes_group);
    for (const std::string& name : text.attribute_names()) {
      checkpoint.text_attributes[name] = text.read_text_attribute(name);
    }
    return checkpoint;
  } catch (const std::runtime_error& error) {
    const std::string message = error.what();
    // The HDF5 layer already names the file; other reasons get it prefixed here.
    if (message.find(path) != std::string::npos) throw;
    throw std::runtime_error("checkpoint '" + path + "': " + message);
  }
}

}  // namespace fluidize
