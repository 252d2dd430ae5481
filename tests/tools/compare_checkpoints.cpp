// compare_checkpoints [--ignore NAME,...] A B: exit 0 when every array and numeric attribute of two
// checkpoints (but the named ones) is bitwise identical, 1 (naming the first difference) otherwise.
#include <cstring>
#include <iostream>
#include <set>
#include <sstream>
#include <string>

#include "io/checkpoint.hpp"

namespace {

std::set<std::string> ignored;

template <class Map>
bool same(const Map& a, const Map& b, const char* kind) {
  for (const auto& [key, value] : a) {
    if (ignored.count(key)) continue;
    const auto it = b.find(key);
    if (it == b.end()) {
      std::cerr << kind << " '" << key << "' missing in the second checkpoint\n";
      return false;
    }
    if constexpr (std::is_arithmetic_v<typename Map::mapped_type>) {
      if (std::memcmp(&value, &it->second, sizeof value) != 0) {
        std::cerr << kind << " '" << key << "' differs: " << value << " vs " << it->second << "\n";
        return false;
      }
    } else {
      // An empty array's data() may be null, which memcmp must not get even for 0 bytes.
      if (value.size() != it->second.size() ||
          (!value.empty() && std::memcmp(value.data(), it->second.data(), value.size() * sizeof(value[0])) != 0)) {
        std::size_t k = 0;
        while (k < value.size() && k < it->second.size() && std::memcmp(&value[k], &it->second[k], sizeof value[k]) == 0) ++k;
        std::cerr << kind << " '" << key << "' differs at element " << k << " (sizes " << value.size() << ", "
                  << it->second.size() << ")\n";
        return false;
      }
    }
  }
  for (const auto& entry : b)
    if (!ignored.count(entry.first) && !a.count(entry.first)) {
      std::cerr << kind << " '" << entry.first << "' only in the second checkpoint\n";
      return false;
    }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 5 && std::string(argv[1]) == "--ignore") {
    std::istringstream names(argv[2]);
    for (std::string name; std::getline(names, name, ',');) ignored.insert(name);
    argv += 2;
    argc -= 2;
  }
  if (argc != 3) {
    std::cerr << "usage: compare_checkpoints [--ignore NAME,...] A.h5 B.h5\n";
    return 2;
  }
  try {
    const auto a = fluidize::read_checkpoint(argv[1]);
    const auto b = fluidize::read_checkpoint(argv[2]);
    const bool ok = same(a.real_arrays, b.real_arrays, "array") && same(a.int_arrays, b.int_arrays, "array") &&
                    same(a.real_attributes, b.real_attributes, "attribute") &&
                    same(a.int_attributes, b.int_attributes, "attribute");
    if (ok) std::cout << "checkpoints are bitwise identical\n";
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}
