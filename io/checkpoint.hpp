#pragma once
// Restart files: everything a restart needs as named arrays and scalar attributes, stored in HDF5
// so that every value, NaN payloads and signed zeros included, comes back bit for bit.
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace fluidize {

struct Checkpoint {
  std::map<std::string, double> real_attributes;
  std::map<std::string, long long> int_attributes;
  std::map<std::string, std::string> text_attributes;  // any bytes, any length
  std::map<std::string, std::vector<double>> real_arrays;
  std::map<std::string, std::vector<long long>> int_arrays;
};

// The entry `key` of one of a checkpoint's maps; a missing one is a std::runtime_error naming it.
template <class T>
const T& checkpoint_entry(const std::map<std::string, T>& entries, const std::string& key) {
  const auto it = entries.find(key);
  if (it == entries.end()) throw std::runtime_error("checkpoint: missing entry '" + key + "'");
  return it->second;
}

// Writes path + ".tmp", syncs it to disk, then renames it over path: a crash leaves either the old
// checkpoint or the new one, never half a file. Array names must be non-empty, without '/', not ".".
// Throws std::invalid_argument for a bad name and std::runtime_error naming the file on I/O failure.
void write_checkpoint(const std::string& path, const Checkpoint& checkpoint);

// Throws std::runtime_error naming the path and the reason if the file is missing, not HDF5,
// or not a checkpoint of a format version this code reads.
Checkpoint read_checkpoint(const std::string& path);

}  // namespace fluidize
