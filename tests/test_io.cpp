// Output and restart files: snapshots + XDMF, checkpoints, CSV time series, JSON, SHA-256.
// Host-only code; the files are read back with independent means (the HDF5 C API directly,
// a small XML parser, a JSON string decoder) rather than with the writers' own helpers.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "io/checkpoint.hpp"
#include "io/file_write.hpp"
#include "io/output_directory.hpp"
#include "io/file_hash.hpp"
#include "io/json_writer.hpp"
#include "io/particle_snapshot.hpp"
#include "io/timeseries.hpp"

namespace {
namespace fs = std::filesystem;
using fluidize::Checkpoint;
using fluidize::JsonObject;
using fluidize::ParticleSnapshot;

// A fresh directory per test; the process id keeps the serial and OpenMP binaries apart under ctest -j.
class IoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("fluidize_test_io_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_file(const std::string& path, const std::string& contents) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << contents;
}

template <class T>
bool bitwise_equal(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

bool bitwise_equal(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

double nan_with_payload(std::uint64_t payload) {
  const std::uint64_t bits = 0x7ff8000000000000ULL | payload;
  double value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

// Identifiers of objects (files, datasets, ...) the HDF5 library still holds open.
ssize_t open_hdf5_objects() { return H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL); }

// ---------------------------------------------------------------------------------------------
// An HDF5 reader written straight against the C API, independent of io/hdf5_file.hpp.
struct RawDataset {
  std::vector<hsize_t> dims;
  std::vector<unsigned char> bytes;  // in the memory type asked for
  std::size_t element_size = 0;
  H5T_class_t type_class = H5T_NO_CLASS;
  bool found = false;
};

RawDataset read_raw(const std::string& file_name, const std::string& dataset_name, hid_t memory_type) {
  RawDataset raw;
  const hid_t file = H5Fopen(file_name.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) return raw;
  if (H5Lexists(file, dataset_name.c_str(), H5P_DEFAULT) > 0) {
    const hid_t dataset = H5Dopen2(file, dataset_name.c_str(), H5P_DEFAULT);
    const hid_t space = H5Dget_space(dataset);
    const hid_t type = H5Dget_type(dataset);
    raw.found = true;
    raw.type_class = H5Tget_class(type);
    raw.element_size = H5Tget_size(type);
    raw.dims.resize(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
    H5Sget_simple_extent_dims(space, raw.dims.data(), nullptr);
    const auto count = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space));
    raw.bytes.resize(count * H5Tget_size(memory_type));
    if (count > 0) H5Dread(dataset, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.bytes.data());
    H5Tclose(type);
    H5Sclose(space);
    H5Dclose(dataset);
  }
  H5Fclose(file);
  return raw;
}

template <class T>
std::vector<T> as_vector(const RawDataset& raw) {
  std::vector<T> values(raw.bytes.size() / sizeof(T));
  if (!values.empty()) std::memcpy(values.data(), raw.bytes.data(), raw.bytes.size());
  return values;
}

template <class T>
T read_raw_attribute(const std::string& file_name, const char* name, hid_t memory_type) {
  T value{};
  const hid_t file = H5Fopen(file_name.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t attribute = H5Aopen(file, name, H5P_DEFAULT);
  H5Aread(attribute, memory_type, &value);
  H5Aclose(attribute);
  H5Fclose(file);
  return value;
}

// ---------------------------------------------------------------------------------------------
// A strict little XML reader for the subset XDMF uses: elements, attributes in double quotes,
// text. Throws on anything malformed (unclosed or mismatched tags, duplicate attributes).
struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::vector<XmlElement> children;
  std::string text;

  std::vector<const XmlElement*> all(const std::string& child_name) const {
    std::vector<const XmlElement*> found;
    for (const XmlElement& c : children) {
      if (c.name == child_name) found.push_back(&c);
    }
    return found;
  }
  const XmlElement& one(const std::string& child_name) const {
    const auto found = all(child_name);
    if (found.size() != 1) throw std::runtime_error(name + " has " + std::to_string(found.size()) + " " + child_name);
    return *found.front();
  }
};

class XmlParser {
 public:
  explicit XmlParser(std::string text) : s_(std::move(text)) {}

  XmlElement parse_document() {
    for (;;) {  // prolog: <?xml ...?> and <!DOCTYPE ...>
      skip_space();
      if (starts("<?")) {
        skip_past("?>");
      } else if (starts("<!")) {
        skip_past(">");
      } else {
        break;
      }
    }
    XmlElement root = parse_element();
    skip_space();
    if (pos_ != s_.size()) fail("content after the root element");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw std::runtime_error("XML: " + why + " at offset " + std::to_string(pos_));
  }
  bool starts(const char* p) const { return s_.compare(pos_, std::strlen(p), p) == 0; }
  void skip_space() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  void skip_past(const char* p) {
    const std::size_t at = s_.find(p, pos_);
    if (at == std::string::npos) fail(std::string("no closing ") + p);
    pos_ = at + std::strlen(p);
  }
  void expect(char c) {
    if (pos_ >= s_.size() || s_[pos_] != c) fail(std::string("expected '") + c + "'");
    ++pos_;
  }
  std::string name() {
    const std::size_t begin = pos_;
    while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_' ||
                                s_[pos_] == ':' || s_[pos_] == '-' || s_[pos_] == '.')) {
      ++pos_;
    }
    if (begin == pos_) fail("expected a name");
    return s_.substr(begin, pos_ - begin);
  }
  XmlElement parse_element() {
    expect('<');
    XmlElement e;
    e.name = name();
    for (;;) {
      skip_space();
      if (starts("/>")) {
        pos_ += 2;
        return e;
      }
      if (starts(">")) {
        ++pos_;
        break;
      }
      const std::string key = name();
      skip_space();
      expect('=');
      skip_space();
      expect('"');
      const std::size_t end = s_.find('"', pos_);
      if (end == std::string::npos) fail("unterminated attribute value");
      const std::string value = s_.substr(pos_, end - pos_);
      if (value.find_first_of("<&") != std::string::npos) fail("unescaped character in an attribute");
      pos_ = end + 1;
      if (!e.attributes.emplace(key, value).second) fail("duplicate attribute " + key);
    }
    for (;;) {
      const std::size_t lt = s_.find('<', pos_);
      if (lt == std::string::npos) fail("unclosed element " + e.name);
      e.text += s_.substr(pos_, lt - pos_);
      pos_ = lt;
      if (starts("</")) {
        pos_ += 2;
        if (name() != e.name) fail("mismatched closing tag for " + e.name);
        skip_space();
        expect('>');
        const auto first = e.text.find_first_not_of(" \t\r\n");
        e.text = first == std::string::npos ? "" : e.text.substr(first, e.text.find_last_not_of(" \t\r\n") + 1 - first);
        if (e.text.find('&') != std::string::npos) fail("unescaped & in text");
        return e;
      }
      e.children.push_back(parse_element());
    }
  }

  std::string s_;
  std::size_t pos_ = 0;
};

// ---------------------------------------------------------------------------------------------
// Snapshots.

ParticleSnapshot make_snapshot(std::size_t n, double time, long long step, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  ParticleSnapshot s;
  s.time = time;
  s.step = step;
  for (std::size_t i = 0; i < n; ++i) {
    s.id.push_back(static_cast<long long>(1000000000000LL * static_cast<long long>(seed) + static_cast<long long>(i)));
    s.shape.push_back(static_cast<int>(i % 3));
    s.coordination.push_back(static_cast<int>(rng() % 13));
    double q[4], qn = 0;
    for (double& c : q) {
      c = u(rng);
      qn += c * c;
    }
    for (double c : q) s.quaternion.push_back(c / std::sqrt(qn));
    for (int k = 0; k < 3; ++k) {
      s.position.push_back(u(rng));
      s.semi_axes.push_back(1e-3 * (1.5 + u(rng)));
      s.velocity.push_back(u(rng));
      s.angular_velocity.push_back(100 * u(rng));
      s.force.push_back(1e-6 * u(rng));
      s.torque.push_back(1e-9 * u(rng));
    }
  }
  if (n > 0) {  // values whose bits a careless conversion would change
    s.velocity[0] = nan_with_payload(0x1234);
    s.force[0] = -0.0;
    s.torque[0] = std::numeric_limits<double>::infinity();
    s.angular_velocity[0] = std::numeric_limits<double>::denorm_min();
  }
  return s;
}

void expect_snapshot_file_matches(const std::string& file, const ParticleSnapshot& s) {
  SCOPED_TRACE(file);
  const auto n = static_cast<hsize_t>(s.size());
  EXPECT_TRUE(bitwise_equal(read_raw_attribute<double>(file, "time", H5T_NATIVE_DOUBLE), s.time));
  EXPECT_EQ(read_raw_attribute<long long>(file, "step", H5T_NATIVE_LLONG), s.step);

  const auto check_reals = [&](const char* name, const std::vector<double>& expected, hsize_t columns) {
    const RawDataset raw = read_raw(file, name, H5T_NATIVE_DOUBLE);
    ASSERT_TRUE(raw.found) << name;
    EXPECT_EQ(raw.type_class, H5T_FLOAT) << name;
    EXPECT_EQ(raw.element_size, 8u) << name;
    EXPECT_EQ(raw.dims, (std::vector<hsize_t>{n, columns})) << name;
    EXPECT_TRUE(bitwise_equal(as_vector<double>(raw), expected)) << name;
  };
  check_reals("position", s.position, 3);
  check_reals("quaternion", s.quaternion, 4);
  check_reals("semi_axes", s.semi_axes, 3);
  check_reals("velocity", s.velocity, 3);
  check_reals("angular_velocity", s.angular_velocity, 3);
  check_reals("force", s.force, 3);
  check_reals("torque", s.torque, 3);

  const RawDataset id = read_raw(file, "id", H5T_NATIVE_LLONG);
  EXPECT_EQ(id.dims, std::vector<hsize_t>{n});
  EXPECT_EQ(id.type_class, H5T_INTEGER);
  EXPECT_EQ(as_vector<long long>(id), s.id);
  const RawDataset shape = read_raw(file, "shape", H5T_NATIVE_INT);
  EXPECT_EQ(shape.dims, std::vector<hsize_t>{n});
  EXPECT_EQ(as_vector<int>(shape), s.shape);
  const RawDataset coordination = read_raw(file, "coordination", H5T_NATIVE_INT);
  EXPECT_EQ(coordination.dims, std::vector<hsize_t>{n});
  EXPECT_EQ(as_vector<int>(coordination), s.coordination);
}

TEST_F(IoTest, SnapshotArraysRoundTripBitwise) {
  fluidize::SnapshotWriter writer(dir_.string());
  const std::vector<ParticleSnapshot> snapshots = {make_snapshot(7, 0.0, 0, 1), make_snapshot(0, 0.1, 10, 2),
                                                   make_snapshot(300, 1.0 / 3.0, 123456789012LL, 3)};
  for (const auto& s : snapshots) writer.write(s);
  EXPECT_EQ(writer.count(), 3);
  for (std::size_t k = 0; k < snapshots.size(); ++k) {
    expect_snapshot_file_matches(path(fluidize::snapshot_file_name(static_cast<int>(k))), snapshots[k]);
  }
  EXPECT_EQ(fluidize::snapshot_file_name(42), "particles_000042.h5");
  EXPECT_EQ(open_hdf5_objects(), 0);
}

// The derived arrays against an independent construction: the symmetry axis from the third
// column of the rotation matrix written out by hand, the axes tensor's spectrum from Eigen.
TEST_F(IoTest, SnapshotOrientationAndAxesTensorDescribeTheEllipsoid) {
  ParticleSnapshot s = make_snapshot(200, 0.5, 5, 11);
  // A known case first: +90 degrees about x carries body z to space -y.
  const double h = std::sqrt(0.5);
  s.quaternion[0] = h, s.quaternion[1] = h, s.quaternion[2] = 0, s.quaternion[3] = 0;
  // A quaternion a little off unit length, as the integrator leaves it.
  for (int k = 4; k < 8; ++k) s.quaternion[k] *= 1.001;
  fluidize::SnapshotWriter writer(dir_.string());
  writer.write(s);
  const std::string file = path(fluidize::snapshot_file_name(0));
  const RawDataset axis_raw = read_raw(file, "orientation", H5T_NATIVE_DOUBLE);
  const RawDataset tensor_raw = read_raw(file, "axes_tensor", H5T_NATIVE_DOUBLE);
  ASSERT_EQ(axis_raw.dims, (std::vector<hsize_t>{200, 3}));
  ASSERT_EQ(tensor_raw.dims, (std::vector<hsize_t>{200, 9}));
  const auto axis = as_vector<double>(axis_raw);
  const auto tensor = as_vector<double>(tensor_raw);

  EXPECT_NEAR(axis[0], 0, 1e-15);
  EXPECT_NEAR(axis[1], -1, 1e-15);
  EXPECT_NEAR(axis[2], 0, 1e-15);

  double worst_axis = 0, worst_eigenvalue = 0, worst_eigenvector = 0, worst_symmetry = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    double w = s.quaternion[4 * i], x = s.quaternion[4 * i + 1], y = s.quaternion[4 * i + 2], z = s.quaternion[4 * i + 3];
    const double qn = std::sqrt(w * w + x * x + y * y + z * z);
    w /= qn, x /= qn, y /= qn, z /= qn;
    const Eigen::Vector3d expected_axis(2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y));
    const Eigen::Vector3d got_axis(axis[3 * i], axis[3 * i + 1], axis[3 * i + 2]);
    worst_axis = std::max(worst_axis, (got_axis - expected_axis).norm());

    Eigen::Matrix3d t;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) t(r, c) = tensor[9 * i + 3 * r + c];
    }
    worst_symmetry = std::max(worst_symmetry, (t - t.transpose()).norm() / t.norm());
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(t);
    std::vector<double> expected = {2 * s.semi_axes[3 * i], 2 * s.semi_axes[3 * i + 1], 2 * s.semi_axes[3 * i + 2]};
    std::sort(expected.begin(), expected.end());
    for (int k = 0; k < 3; ++k) {
      worst_eigenvalue = std::max(worst_eigenvalue, std::abs(eigen.eigenvalues()(k) - expected[k]) / expected[k]);
    }
    // The body z axis carries the full length 2c.
    const double c2 = 2 * s.semi_axes[3 * i + 2];
    worst_eigenvector = std::max(worst_eigenvector, (t * expected_axis - c2 * expected_axis).norm() / c2);
  }
  EXPECT_LT(worst_axis, 1e-14);
  EXPECT_LT(worst_symmetry, 1e-14);
  EXPECT_LT(worst_eigenvalue, 1e-12);
  EXPECT_LT(worst_eigenvector, 1e-13);
  std::printf("orientation: worst |axis error| %.3g; axes tensor: worst relative eigenvalue error %.3g, "
              "eigenvector residual %.3g, asymmetry %.3g\n",
              worst_axis, worst_eigenvalue, worst_eigenvector, worst_symmetry);
}

// The checks a reader (ParaView's XDMF reader) relies on: well-formed XML, one uniform grid
// per snapshot in time order, and every DataItem naming an existing dataset of its dimensions.
void expect_xdmf_describes(const fs::path& dir, const std::vector<ParticleSnapshot>& expected,
                           const std::vector<int>& indices) {
  const std::string text = read_file((dir / "particles.xdmf").string());
  XmlElement root;
  ASSERT_NO_THROW(root = XmlParser(text).parse_document()) << text;
  ASSERT_EQ(root.name, "Xdmf");
  const XmlElement& collection = root.one("Domain").one("Grid");
  EXPECT_EQ(collection.attributes.at("GridType"), "Collection");
  EXPECT_EQ(collection.attributes.at("CollectionType"), "Temporal");
  const auto grids = collection.all("Grid");
  ASSERT_EQ(grids.size(), expected.size());
  for (std::size_t g = 0; g < grids.size(); ++g) {
    const XmlElement& grid = *grids[g];
    const ParticleSnapshot& s = expected[g];
    const std::string file_name = fluidize::snapshot_file_name(indices[g]);
    SCOPED_TRACE(file_name);
    EXPECT_EQ(grid.attributes.at("GridType"), "Uniform");
    EXPECT_TRUE(bitwise_equal(std::stod(grid.one("Time").attributes.at("Value")), s.time));
    const XmlElement& topology = grid.one("Topology");
    EXPECT_EQ(topology.attributes.at("TopologyType"), "Polyvertex");
    EXPECT_EQ(topology.attributes.at("NumberOfElements"), std::to_string(s.size()));

    std::vector<std::pair<std::string, const XmlElement*>> items = {{"geometry", &grid.one("Geometry").one("DataItem")}};
    EXPECT_EQ(grid.one("Geometry").attributes.at("GeometryType"), "XYZ");
    std::vector<std::string> attribute_names;
    for (const XmlElement* a : grid.all("Attribute")) {
      items.emplace_back(a->attributes.at("Name"), &a->one("DataItem"));
      attribute_names.push_back(a->attributes.at("Name"));
      const std::string type = a->attributes.at("AttributeType");
      const std::string dims = a->one("DataItem").attributes.at("Dimensions");
      const std::size_t components = dims.find(' ') == std::string::npos ? 1 : std::stoul(dims.substr(dims.find(' ')));
      const std::map<std::string, std::size_t> components_of_type = {
          {"Scalar", 1}, {"Vector", 3}, {"Matrix", 4}, {"Tensor", 9}};
      EXPECT_EQ(components_of_type.at(type), components) << a->attributes.at("Name");
      EXPECT_EQ(a->attributes.at("Center"), "Node");
    }
    for (const char* needed : {"id", "shape", "coordination", "velocity", "angular_velocity", "force", "torque",
                               "semi_axes", "quaternion", "orientation", "axes_tensor"}) {
      EXPECT_NE(std::find(attribute_names.begin(), attribute_names.end(), needed), attribute_names.end()) << needed;
    }
    for (const auto& [label, item] : items) {
      SCOPED_TRACE(label);
      EXPECT_EQ(item->attributes.at("Format"), "HDF");
      const std::string& reference = item->text;
      const std::size_t colon = reference.find(":/");
      ASSERT_NE(colon, std::string::npos) << reference;
      EXPECT_EQ(reference.substr(0, colon), file_name);
      ASSERT_TRUE(fs::exists(dir / reference.substr(0, colon))) << reference;
      const RawDataset raw = read_raw((dir / reference.substr(0, colon)).string(), reference.substr(colon + 2),
                                      H5T_NATIVE_UCHAR);
      ASSERT_TRUE(raw.found) << reference;
      std::string dims;
      for (const hsize_t d : raw.dims) dims += (dims.empty() ? "" : " ") + std::to_string(d);
      EXPECT_EQ(item->attributes.at("Dimensions"), dims) << reference;
      EXPECT_EQ(item->attributes.at("Precision"), std::to_string(raw.element_size)) << reference;
      EXPECT_EQ(item->attributes.at("NumberType"), raw.type_class == H5T_FLOAT ? "Float" : "Int") << reference;
    }
  }
}

TEST_F(IoTest, XdmfListsEverySnapshotWithTimesSizesAndExistingFiles) {
  fluidize::SnapshotWriter writer(dir_.string());
  std::vector<ParticleSnapshot> written;
  const std::vector<std::size_t> sizes = {5, 1, 0, 17};
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    written.push_back(make_snapshot(sizes[k], 0.1 * static_cast<double>(k) + 1.0 / 3.0, 7 * static_cast<long long>(k), k));
    writer.write(written.back());
    std::vector<int> indices(written.size());
    for (std::size_t j = 0; j < indices.size(); ++j) indices[j] = static_cast<int>(j);
    expect_xdmf_describes(dir_, written, indices);  // after every write, not only at the end
  }
  EXPECT_EQ(writer.count(), 4);
  EXPECT_FALSE(fs::exists(path("particles.xdmf.tmp")));
  EXPECT_FALSE(fs::exists(path("particles_000000.h5.tmp")));
}

TEST_F(IoTest, SnapshotResumeDropsLaterSnapshotsAndNumbersOn) {
  std::vector<ParticleSnapshot> written;
  {
    fluidize::SnapshotWriter writer(dir_.string());
    for (int k = 0; k < 4; ++k) {
      written.push_back(make_snapshot(3 + static_cast<std::size_t>(k), 0.25 * k, 100 * k, static_cast<std::uint64_t>(k)));
      writer.write(written.back());
    }
  }
  write_file(path("particles_000009.h5.tmp"), "half a file from a crash");
  write_file(path("unrelated.txt"), "keep me");

  fluidize::SnapshotWriter resumed = fluidize::SnapshotWriter::resume(dir_.string(), 0.25);
  EXPECT_EQ(resumed.count(), 2);
  EXPECT_TRUE(fs::exists(path("particles_000001.h5")));
  EXPECT_FALSE(fs::exists(path("particles_000002.h5")));
  EXPECT_FALSE(fs::exists(path("particles_000003.h5")));
  EXPECT_FALSE(fs::exists(path("particles_000009.h5.tmp")));
  EXPECT_TRUE(fs::exists(path("unrelated.txt")));
  expect_xdmf_describes(dir_, {written[0], written[1]}, {0, 1});

  const ParticleSnapshot again = make_snapshot(9, 0.5, 200, 99);
  resumed.write(again);
  expect_snapshot_file_matches(path("particles_000002.h5"), again);
  expect_xdmf_describes(dir_, {written[0], written[1], again}, {0, 1, 2});

  // A new series in the same directory starts from scratch.
  fluidize::SnapshotWriter fresh(dir_.string());
  EXPECT_EQ(fresh.count(), 0);
  EXPECT_FALSE(fs::exists(path("particles_000000.h5")));
  EXPECT_TRUE(fs::exists(path("unrelated.txt")));
  EXPECT_EQ(open_hdf5_objects(), 0);
}

// The extra per-particle arrays (forces taken apart, cluster labels): written under their names,
// indexed in the XDMF with their types and widths, and still indexed after a resume.
TEST_F(IoTest, ExtraParticleFieldsAreWrittenAndIndexedAcrossResume) {
  auto with_fields = [](std::size_t n, double time, long long step) {
    ParticleSnapshot s = make_snapshot(n, time, step, static_cast<std::uint64_t>(step));
    fluidize::ParticleField force{"contact_force", 3, {}, {}};
    fluidize::ParticleField label{"bond_cluster", 1, {}, {}};
    for (std::size_t i = 0; i < n; ++i) {
      label.integer.push_back(1000 + static_cast<long long>(i / 2));
      for (int c = 0; c < 3; ++c) force.real.push_back(0.5 * static_cast<double>(i) + c);
    }
    s.fields = {force, label};
    return s;
  };
  std::vector<ParticleSnapshot> written;
  {
    fluidize::SnapshotWriter writer(dir_.string());
    for (int k = 0; k < 3; ++k) {
      written.push_back(with_fields(4 + static_cast<std::size_t>(k), 0.1 * k, 10 * k));
      writer.write(written.back());
    }
  }
  const std::string before = read_file(path("particles.xdmf"));
  for (const char* name : {"contact_force", "bond_cluster"})
    EXPECT_NE(before.find(std::string("Name=\"") + name + "\""), std::string::npos) << name;
  expect_xdmf_describes(dir_, written, {0, 1, 2});
  EXPECT_EQ(as_vector<long long>(read_raw(path("particles_000001.h5"), "bond_cluster", H5T_NATIVE_LLONG)),
            written[1].fields[1].integer);
  EXPECT_EQ(as_vector<double>(read_raw(path("particles_000001.h5"), "contact_force", H5T_NATIVE_DOUBLE)),
            written[1].fields[0].real);
  fluidize::SnapshotWriter resumed = fluidize::SnapshotWriter::resume(dir_.string(), 0.15);
  EXPECT_EQ(resumed.count(), 2);
  expect_xdmf_describes(dir_, {written[0], written[1]}, {0, 1});
  EXPECT_NE(read_file(path("particles.xdmf")).find("Name=\"bond_cluster\""), std::string::npos);

  ParticleSnapshot bad = with_fields(3, 0.2, 20);
  bad.fields[0].real.pop_back();
  EXPECT_THROW(resumed.write(bad), std::invalid_argument);
  bad = with_fields(3, 0.2, 20);
  bad.fields[1].name = "a/b";
  EXPECT_THROW(resumed.write(bad), std::invalid_argument);
  EXPECT_EQ(open_hdf5_objects(), 0);
}

TEST_F(IoTest, SnapshotWithWrongArrayLengthIsRejectedByName) {
  ParticleSnapshot s = make_snapshot(4, 0, 0, 1);
  s.angular_velocity.pop_back();
  fluidize::SnapshotWriter writer(dir_.string());
  try {
    writer.write(s);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("angular_velocity"), std::string::npos) << e.what();
  }
  EXPECT_EQ(writer.count(), 0);
  EXPECT_FALSE(fs::exists(path("particles_000000.h5")));
}

// ---------------------------------------------------------------------------------------------
// Checkpoints.

Checkpoint make_checkpoint() {
  Checkpoint c;
  c.real_attributes["time"] = 0.1 + 0.2;
  c.real_attributes["nan"] = nan_with_payload(0xabcdef);
  c.real_attributes["minus_inf"] = -std::numeric_limits<double>::infinity();
  c.real_attributes["minus_zero"] = -0.0;
  c.real_attributes["tiny"] = std::numeric_limits<double>::denorm_min();
  c.int_attributes["step"] = 123456789012345LL;
  c.int_attributes["min"] = std::numeric_limits<long long>::min();
  c.int_attributes["max"] = std::numeric_limits<long long>::max();
  c.int_attributes["time"] = -1;  // same key as a real attribute: the maps are separate
  std::string long_text;
  for (int k = 0; k < 1 << 20; ++k) long_text.push_back(static_cast<char>((k * 7919) & 0xff));  // NULs included
  c.text_attributes["long"] = long_text;
  c.text_attributes["empty"] = "";
  c.text_attributes["case yaml"] = "name: \"bed\"\nseed: 7\n";
  c.text_attributes["trailing_nul"] = std::string("ab\0\0", 4);
  std::mt19937_64 rng(5);
  std::vector<double> position(3000);
  for (double& v : position) v = std::uniform_real_distribution<double>(-1, 1)(rng);
  position[17] = nan_with_payload(1);
  position[18] = std::numeric_limits<double>::infinity();
  position[19] = -0.0;
  c.real_arrays["position"] = position;
  c.real_arrays["empty"] = {};
  c.real_arrays["one"] = {std::numeric_limits<double>::max()};
  c.int_arrays["id"] = {0, -1, std::numeric_limits<long long>::max(), std::numeric_limits<long long>::min()};
  c.int_arrays["empty"] = {};
  c.int_arrays["position"] = {1, 2, 3};
  return c;
}

void expect_bitwise_equal(const Checkpoint& a, const Checkpoint& b) {
  ASSERT_EQ(a.real_attributes.size(), b.real_attributes.size());
  for (const auto& [name, value] : a.real_attributes) {
    ASSERT_EQ(b.real_attributes.count(name), 1u) << name;
    EXPECT_TRUE(bitwise_equal(value, b.real_attributes.at(name))) << name;
  }
  EXPECT_EQ(a.int_attributes, b.int_attributes);
  EXPECT_EQ(a.text_attributes, b.text_attributes);
  ASSERT_EQ(a.real_arrays.size(), b.real_arrays.size());
  for (const auto& [name, values] : a.real_arrays) {
    ASSERT_EQ(b.real_arrays.count(name), 1u) << name;
    EXPECT_TRUE(bitwise_equal(values, b.real_arrays.at(name))) << name;
  }
  EXPECT_EQ(a.int_arrays, b.int_arrays);
}

TEST_F(IoTest, CheckpointRoundTripsBitwise) {
  const Checkpoint written = make_checkpoint();
  const std::string file = path("restart.h5");
  fluidize::write_checkpoint(file, written);
  EXPECT_FALSE(fs::exists(file + ".tmp"));
  const Checkpoint read = fluidize::read_checkpoint(file);
  expect_bitwise_equal(written, read);
  EXPECT_EQ(read.text_attributes.at("long").size(), std::size_t{1} << 20);
  EXPECT_EQ(read.text_attributes.at("trailing_nul").size(), 4u);

  // Overwriting replaces the old contents entirely.
  Checkpoint smaller;
  smaller.real_attributes["time"] = 2.5;
  fluidize::write_checkpoint(file, smaller);
  expect_bitwise_equal(smaller, fluidize::read_checkpoint(file));
  EXPECT_FALSE(fs::exists(file + ".tmp"));
  EXPECT_EQ(open_hdf5_objects(), 0);
}

std::string error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no std::runtime_error)";
}

TEST_F(IoTest, CheckpointErrorsNameTheFileAndTheReason) {
  const std::string missing = path("no_such_checkpoint.h5");
  const std::string missing_error = error_of([&] { fluidize::read_checkpoint(missing); });
  EXPECT_NE(missing_error.find(missing), std::string::npos) << missing_error;
  EXPECT_NE(missing_error.find("does not exist"), std::string::npos) << missing_error;

  const std::string text = path("notes.h5");
  write_file(text, "this is not HDF5 at all\n");
  const std::string text_error = error_of([&] { fluidize::read_checkpoint(text); });
  EXPECT_NE(text_error.find(text), std::string::npos) << text_error;
  EXPECT_NE(text_error.find("not an HDF5 file"), std::string::npos) << text_error;

  // A valid HDF5 file that is not a checkpoint: a particle snapshot.
  fluidize::SnapshotWriter(dir_.string()).write(make_snapshot(2, 0, 0, 1));
  const std::string snapshot = path(fluidize::snapshot_file_name(0));
  const std::string snapshot_error = error_of([&] { fluidize::read_checkpoint(snapshot); });
  EXPECT_NE(snapshot_error.find(snapshot), std::string::npos) << snapshot_error;
  EXPECT_NE(snapshot_error.find("not a Fluidize checkpoint"), std::string::npos) << snapshot_error;

  // A checkpoint cut short (truncated to half its size) is reported, not half read.
  const std::string file = path("restart.h5");
  fluidize::write_checkpoint(file, make_checkpoint());
  fs::resize_file(file, fs::file_size(file) / 2);
  const std::string truncated_error = error_of([&] { fluidize::read_checkpoint(file); });
  EXPECT_NE(truncated_error.find(file), std::string::npos) << truncated_error;

  // Writing into a directory that does not exist fails with the file's name, leaving nothing.
  const std::string unwritable = path("no/such/dir/restart.h5");
  const std::string write_error = error_of([&] { fluidize::write_checkpoint(unwritable, make_checkpoint()); });
  EXPECT_NE(write_error.find(unwritable), std::string::npos) << write_error;
  std::printf("missing: %s\nnot HDF5: %s\nnot a checkpoint: %s\ntruncated: %s\nunwritable: %s\n",
              missing_error.c_str(), text_error.c_str(), snapshot_error.c_str(), truncated_error.c_str(),
              write_error.c_str());

  // Nothing stays open after all these failures.
  EXPECT_EQ(open_hdf5_objects(), 0);
}

TEST_F(IoTest, CheckpointRejectsUnstorableNamesWithoutLeavingFiles) {
  const std::string file = path("restart.h5");
  Checkpoint c;
  c.real_arrays["a/b"] = {1.0};
  EXPECT_THROW(fluidize::write_checkpoint(file, c), std::invalid_argument);
  EXPECT_FALSE(fs::exists(file));
  EXPECT_FALSE(fs::exists(file + ".tmp"));
  EXPECT_EQ(open_hdf5_objects(), 0);
}

// ---------------------------------------------------------------------------------------------
// Checked writes and the output directory.

TEST_F(IoTest, WholeFileWritesReplaceAtomicallyAndNameTheSystemsReason) {
  const std::string file = path("summary.json");
  fluidize::write_file_atomically(file, "old\n");
  fluidize::write_file_atomically(file, "new\n", /*sync=*/true);
  EXPECT_EQ(read_file(file), "new\n");
  EXPECT_FALSE(fs::exists(file + ".tmp"));

  const std::string nowhere = path("no/such/dir/summary.json");
  const std::string error = error_of([&] { fluidize::write_file_atomically(nowhere, "x"); });
  EXPECT_NE(error.find(nowhere), std::string::npos) << error;
  EXPECT_NE(error.find("No such file or directory"), std::string::npos) << error;

  // A directory where the file should be: the rename fails, the temporary goes, the reason is named.
  fs::create_directories(path("taken/inner"));
  const std::string taken = error_of([&] { fluidize::write_file_atomically(path("taken"), "x"); });
  EXPECT_NE(taken.find("cannot replace it"), std::string::npos) << taken;
  EXPECT_FALSE(fs::exists(path("taken.tmp")));

  const std::string append = error_of([&] { fluidize::AppendFile(path("taken"), fluidize::AppendFile::Mode::append); });
  EXPECT_NE(append.find("Is a directory"), std::string::npos) << append;
  std::printf("missing directory: %s\ndirectory in the way: %s\nappend: %s\n", error.c_str(), taken.c_str(),
              append.c_str());
}

TEST_F(IoTest, OutputDirectoryHeldByOneRunAndOneCase) {
  using fluidize::OutputClaim;
  using fluidize::OutputDirectory;
  using fluidize::OutputDirectoryError;
  const std::string out = path("out");
  const OutputClaim fresh{out, "case-a", "a.yaml", false, false};
  std::string busy;
  {
    const OutputDirectory held(fresh);
    // flock locks belong to an open file: a second claim in this process conflicts like another run's.
    busy = error_of([&] { OutputDirectory second(fresh); });
    EXPECT_NE(busy.find("in use by another run (pid " + std::to_string(::getpid())), std::string::npos) << busy;
    EXPECT_NE(busy.find("a.yaml"), std::string::npos) << busy;
    write_file(path("out/timeseries.csv"), "time\n0\n");
    write_file(path("out/particles_000000.h5"), "x");
  }
  EXPECT_EQ(fluidize::run_results_in(out), (std::vector<std::string>{"particles_000000.h5", "timeseries.csv"}));
  // Released: a fresh run is refused for the results, not the lock.
  const std::string earlier = error_of([&] { OutputDirectory again(fresh); });
  EXPECT_NE(earlier.find("holds an earlier run's results (particles_000000.h5, timeseries.csv)"), std::string::npos)
      << earlier;
  EXPECT_THROW(OutputDirectory{fresh}, OutputDirectoryError);
  // The same case may restart into it and keeps its results; another case may not.
  { const OutputDirectory resumed(OutputClaim{out, "case-a", "a.yaml", true, false}); }
  EXPECT_EQ(fluidize::run_results_in(out).size(), 2u);
  const std::string other = error_of([&] { OutputDirectory b(OutputClaim{out, "case-b", "b.yaml", true, false}); });
  EXPECT_NE(other.find("holds the results of another case file"), std::string::npos) << other;
  // --overwrite: the results and a killed run's temporaries go; other files stay.
  write_file(path("out/checkpoint.h5.tmp"), "x");
  write_file(path("out/notes.txt"), "mine");
  { const OutputDirectory replaced(OutputClaim{out, "case-b", "b.yaml", false, true}); }
  EXPECT_TRUE(fluidize::run_results_in(out).empty());
  EXPECT_FALSE(fs::exists(path("out/checkpoint.h5.tmp")));
  EXPECT_EQ(read_file(path("out/notes.txt")), "mine");
  // A file where the directory should be.
  write_file(path("plain"), "x");
  const std::string not_directory = error_of([&] { OutputDirectory p(OutputClaim{path("plain"), "c", "c.yaml"}); });
  EXPECT_NE(not_directory.find(path("plain")), std::string::npos) << not_directory;
  std::printf("busy: %s\nearlier results: %s\nother case: %s\nnot a directory: %s\n", busy.c_str(),
              earlier.c_str(), other.c_str(), not_directory.c_str());
}

// ---------------------------------------------------------------------------------------------
// Time series.

TEST_F(IoTest, TimeseriesWritesHeaderAndFullPrecisionRows) {
  const std::string file = path("series.csv");
  fluidize::TimeseriesWriter writer(file, {"time", "kinetic_energy", "count"});
  const std::vector<std::vector<double>> rows = {
      {0.0, 1.0 / 3.0, 12}, {0.1, 2.0 / 3.0 * 1e-300, -0.0}, {0.30000000000000004, 6.02214076e23, 5e-324}};
  for (const auto& r : rows) writer.write_row(r);
  // Visible at once (flushed), before the writer goes away.
  std::istringstream in(read_file(file));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "time,kinetic_energy,count");
  for (const auto& r : rows) {
    ASSERT_TRUE(std::getline(in, line));
    std::istringstream fields(line);
    std::string field;
    for (const double expected : r) {
      ASSERT_TRUE(std::getline(fields, field, ','));
      EXPECT_TRUE(bitwise_equal(std::strtod(field.c_str(), nullptr), expected)) << field;
    }
  }
  EXPECT_THROW(writer.write_row({1.0}), std::invalid_argument);
  EXPECT_THROW(fluidize::TimeseriesWriter(path("bad.csv"), {"a,b"}), std::invalid_argument);
}

TEST_F(IoTest, TimeseriesResumeKeepsEarlierRowsExactlyAndDropsLaterOnes) {
  const std::string file = path("series.csv");
  const std::vector<std::string> columns = {"time", "value"};
  std::vector<double> times;
  std::string expected_after_resume;
  {
    fluidize::TimeseriesWriter writer(file, columns);
    for (int k = 0; k < 8; ++k) {
      times.push_back(0.1 * k);
      writer.write_row({times.back(), std::sqrt(2.0) * k});
      if (k == 4) expected_after_resume = read_file(file);
    }
  }
  // A crash in the middle of a row leaves an unfinished last line.
  std::ofstream(file, std::ios::app) << "0.8000000000000000";

  auto writer = fluidize::TimeseriesWriter::resume(file, columns, times[4]);
  EXPECT_EQ(read_file(file), expected_after_resume);
  writer.write_row({times[4] + 0.05, -1.0});
  EXPECT_EQ(read_file(file), expected_after_resume + "0.45000000000000001,-1\n");
  EXPECT_FALSE(fs::exists(file + ".tmp"));

  // Resuming before the first row keeps the header only; changed columns are refused.
  fluidize::TimeseriesWriter::resume(file, columns, -1.0);
  EXPECT_EQ(read_file(file), "time,value\n");
  EXPECT_THROW(fluidize::TimeseriesWriter::resume(file, {"time", "other"}, 1.0), std::runtime_error);
  // A missing file starts anew.
  fluidize::TimeseriesWriter::resume(path("new.csv"), columns, 1.0).write_row({0.5, 1});
  EXPECT_EQ(read_file(path("new.csv")), "time,value\n0.5,1\n");
}

// ---------------------------------------------------------------------------------------------
// JSON.

// Decodes one JSON string literal (quotes included): the oracle for json_quote.
std::string decode_json_string(const std::string& literal) {
  if (literal.size() < 2 || literal.front() != '"' || literal.back() != '"') throw std::runtime_error("no quotes");
  std::string out;
  for (std::size_t k = 1; k + 1 < literal.size(); ++k) {
    const char c = literal[k];
    if (static_cast<unsigned char>(c) < 0x20) throw std::runtime_error("raw control character");
    if (c == '"') throw std::runtime_error("unescaped quote");
    if (c != '\\') {
      out += c;
      continue;
    }
    const char e = literal.at(++k);
    const std::map<char, char> simple = {{'"', '"'}, {'\\', '\\'}, {'/', '/'}, {'b', '\b'},
                                         {'f', '\f'}, {'n', '\n'},  {'r', '\r'}, {'t', '\t'}};
    if (simple.count(e)) {
      out += simple.at(e);
    } else if (e == 'u') {
      const unsigned code = static_cast<unsigned>(std::stoul(literal.substr(k + 1, 4), nullptr, 16));
      if (code >= 0x80) throw std::runtime_error("\\u beyond ASCII not expected");
      out += static_cast<char>(code);
      k += 4;
    } else {
      throw std::runtime_error("bad escape");
    }
  }
  return out;
}

TEST(Json, EscapesEveryByteReversibly) {
  EXPECT_EQ(fluidize::json_quote("say \"hi\"\\ \n\t\r\b\f\x01\x1f"),
            "\"say \\\"hi\\\"\\\\ \\n\\t\\r\\b\\f\\u0001\\u001f\"");
  std::string all_bytes;
  for (int b = 1; b < 256; ++b) all_bytes.push_back(static_cast<char>(b));
  EXPECT_EQ(decode_json_string(fluidize::json_quote(all_bytes)), all_bytes);
  EXPECT_EQ(fluidize::json_quote(std::string("a\0b", 3)), "\"a\\u0000b\"");
  EXPECT_EQ(fluidize::json_quote("Zürich"), "\"Zürich\"");  // UTF-8 passes through
}

TEST(Json, NumbersAreShortestExactOrNull) {
  EXPECT_EQ(fluidize::json_number(0.1), "0.1");
  EXPECT_EQ(fluidize::json_number(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(fluidize::json_number(-2.5e-300), "-2.5e-300");
  EXPECT_EQ(fluidize::json_number(1e21), "1e+21");
  EXPECT_EQ(fluidize::json_number(3.0), "3");
  EXPECT_EQ(fluidize::json_number(std::nan("")), "null");
  EXPECT_EQ(fluidize::json_number(-std::numeric_limits<double>::infinity()), "null");
  std::mt19937_64 rng(3);
  for (int k = 0; k < 2000; ++k) {
    const double v = std::ldexp(std::uniform_real_distribution<double>(-1, 1)(rng), static_cast<int>(rng() % 200) - 100);
    EXPECT_TRUE(bitwise_equal(std::strtod(fluidize::json_number(v).c_str(), nullptr), v)) << v;
  }
}

TEST(Json, NestedObjectPrettyPrinted) {
  JsonObject inner;
  inner.set("dt", 1e-6).set("cohesion", false).set("label", "a \"quoted\" \\ word");
  JsonObject root;
  root.set("name", std::string("bed\n1"))
      .set("particles", 1200)
      .set("steps", 123456789012LL)
      .set("bytes", std::size_t{42})
      .set("settled", true)
      .set("porosity", std::nan(""))
      .set("timing", inner)
      .set("backends", std::vector<std::string>{"Serial", "OpenMP"})
      .set("empty", JsonObject())
      .set("series", std::vector<double>{0.5, std::numeric_limits<double>::infinity(), -1})
      .set("axes", {1.0, 2})
      .set("tags", {"x", "y"})
      .set("unsigned", 7u)
      .set("particles", 1201);  // replaces in place
  root.set_null("error");
  const std::string expected =
      "{\n"
      "  \"name\": \"bed\\n1\",\n"
      "  \"particles\": 1201,\n"
      "  \"steps\": 123456789012,\n"
      "  \"bytes\": 42,\n"
      "  \"settled\": true,\n"
      "  \"porosity\": null,\n"
      "  \"timing\": {\n"
      "    \"dt\": 1e-06,\n"
      "    \"cohesion\": false,\n"
      "    \"label\": \"a \\\"quoted\\\" \\\\ word\"\n"
      "  },\n"
      "  \"backends\": [\"Serial\", \"OpenMP\"],\n"
      "  \"empty\": {},\n"
      "  \"series\": [0.5, null, -1],\n"
      "  \"axes\": [1, 2],\n"
      "  \"tags\": [\"x\", \"y\"],\n"
      "  \"unsigned\": 7,\n"
      "  \"error\": null\n"
      "}\n";
  EXPECT_EQ(root.dump(), expected);
  EXPECT_EQ(root.size(), 14u);
  EXPECT_TRUE(root.contains("timing"));
  EXPECT_FALSE(root.contains("dt"));
  EXPECT_EQ(JsonObject().set("a", JsonObject().set("b", 1)).dump(4), "{\n    \"a\": {\n        \"b\": 1\n    }\n}\n");
}

// ---------------------------------------------------------------------------------------------
// SHA-256, FIPS 180-4 / NIST example vectors.

TEST(Sha256, FipsVectors) {
  EXPECT_EQ(fluidize::sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(fluidize::sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(fluidize::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(fluidize::sha256_hex("abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmno"
                                 "ijklmnopjklmnopqklmnopqrlmnopqrsmnopqrstnopqrstu"),
            "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1");
  EXPECT_EQ(fluidize::sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

// Lengths around the padding boundaries (55/56/64 bytes), digests from coreutils sha256sum.
TEST(Sha256, PaddingBoundaries) {
  EXPECT_EQ(fluidize::sha256_hex(std::string(55, 'a')), "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318");
  EXPECT_EQ(fluidize::sha256_hex(std::string(56, 'a')), "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a");
  EXPECT_EQ(fluidize::sha256_hex(std::string(64, 'a')), "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb");
}

TEST_F(IoTest, Sha256InPiecesAndOfFilesMatchesOneShot) {
  std::string message;
  for (int k = 0; k < 1000; ++k) message.push_back(static_cast<char>((k * 131 + 7) & 0xff));
  const std::string whole = fluidize::sha256_hex(message);
  for (std::size_t piece : {1, 3, 55, 56, 63, 64, 65, 127, 999}) {
    fluidize::Sha256 hash;
    for (std::size_t at = 0; at < message.size(); at += piece) hash.update(message.substr(at, piece));
    const auto digest = hash.finish();
    std::string hex;
    char two[3];
    for (auto b : digest) {
      std::snprintf(two, sizeof two, "%02x", b);
      hex += two;
    }
    EXPECT_EQ(hex, whole) << "pieces of " << piece;
  }
  write_file(path("million_a"), std::string(1000000, 'a'));
  EXPECT_EQ(fluidize::sha256_file_hex(path("million_a")),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  EXPECT_THROW(fluidize::sha256_file_hex(path("missing")), std::runtime_error);
}

}  // namespace
