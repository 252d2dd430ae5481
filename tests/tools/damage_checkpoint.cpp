// damage_checkpoint IN OUT ARRAY INDEX VALUE: copies a checkpoint with one entry of a real array
// (or, for an int array, an integer) replaced, as a damaged or hand-edited file would hold it.
// VALUE may be nan, inf or a number. Exit 0 when written, 2 on bad arguments.
#include <cmath>
#include <iostream>
#include <limits>
#include <string>

#include "io/checkpoint.hpp"

int main(int argc, char** argv) {
  if (argc != 6) {
    std::cerr << "usage: damage_checkpoint IN OUT ARRAY INDEX VALUE\n";
    return 2;
  }
  fluidize::Checkpoint ck = fluidize::read_checkpoint(argv[1]);
  const std::string array = argv[3], text = argv[5];
  const std::size_t index = std::stoul(argv[4]);
  const double value = text == "nan"   ? std::numeric_limits<double>::quiet_NaN()
                       : text == "inf" ? std::numeric_limits<double>::infinity()
                                       : std::stod(text);
  if (auto real = ck.real_arrays.find(array); real != ck.real_arrays.end() && index < real->second.size()) {
    real->second[index] = value;
  } else if (auto whole = ck.int_arrays.find(array); whole != ck.int_arrays.end() && index < whole->second.size()) {
    whole->second[index] = static_cast<long long>(value);
  } else {
    std::cerr << "damage_checkpoint: no entry " << index << " in an array '" << array << "'\n";
    return 2;
  }
  fluidize::write_checkpoint(argv[2], ck);
  return 0;
}
