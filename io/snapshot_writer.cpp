#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <locale>
#include <sstream>
#include <stdexcept>

#include "core/quaternion.hpp"
#include "io/file_write.hpp"
#include "io/hdf5_file.hpp"
#include "io/particle_snapshot.hpp"

namespace fluidize {
namespace fs = std::filesystem;

namespace {

constexpr const char* file_prefix = "particles_";
constexpr const char* file_suffix = ".h5";
constexpr const char* xdmf_name = "particles.xdmf";

// How each array appears in the XDMF file. Position is the geometry, not an attribute.
struct FieldLayout {
  const char* name;
  int components;
  const char* attribute_type;  // XDMF AttributeType
  const char* number_type;     // XDMF NumberType
  int precision;               // bytes per element
};
constexpr FieldLayout attribute_fields[] = {
    {"id", 1, "Scalar", "Int", 8},
    {"shape", 1, "Scalar", "Int", 4},
    {"coordination", 1, "Scalar", "Int", 4},
    {"velocity", 3, "Vector", "Float", 8},
    {"angular_velocity", 3, "Vector", "Float", 8},
    {"force", 3, "Vector", "Float", 8},
    {"torque", 3, "Vector", "Float", 8},
    {"semi_axes", 3, "Vector", "Float", 8},
    {"orientation", 3, "Vector", "Float", 8},
    {"quaternion", 4, "Matrix", "Float", 8},
    {"axes_tensor", 9, "Tensor", "Float", 8},
};

// The index of a snapshot file name, or -1 if the name is not one of ours.
int parse_snapshot_index(const std::string& name) {
  const std::string prefix = file_prefix, suffix = file_suffix;
  if (name.size() < prefix.size() + 6 + suffix.size() || name.compare(0, prefix.size(), prefix) != 0 ||
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) {
    return -1;
  }
  const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  if (digits.size() > 9 || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return -1;
  }
  return std::stoi(digits);
}

bool is_leftover_temporary(const std::string& name) {
  const std::string tmp = ".tmp";
  return name.size() > tmp.size() && name.compare(name.size() - tmp.size(), tmp.size(), tmp) == 0 &&
         (parse_snapshot_index(name.substr(0, name.size() - tmp.size())) >= 0 ||
          name == std::string(xdmf_name) + tmp);
}

// Read whole before anything is removed: deleting while iterating leaves the iteration unspecified.
std::vector<fs::path> directory_listing(const std::string& directory) {
  std::vector<fs::path> paths;
  for (const auto& item : fs::directory_iterator(directory)) paths.push_back(item.path());
  return paths;
}

void require_length(const char* field, std::size_t actual, std::size_t particles, std::size_t per_particle) {
  if (actual != particles * per_particle) {
    throw std::invalid_argument(std::string("ParticleSnapshot: ") + field + " has " + std::to_string(actual) +
                                " values, expected " + std::to_string(per_particle) + " x " +
                                std::to_string(particles) + " particles");
  }
}

void validate(const ParticleSnapshot& s) {
  const std::size_t n = s.size();
  require_length("shape", s.shape.size(), n, 1);
  require_length("coordination", s.coordination.size(), n, 1);
  require_length("position", s.position.size(), n, 3);
  require_length("quaternion", s.quaternion.size(), n, 4);
  require_length("semi_axes", s.semi_axes.size(), n, 3);
  require_length("velocity", s.velocity.size(), n, 3);
  require_length("angular_velocity", s.angular_velocity.size(), n, 3);
  require_length("force", s.force.size(), n, 3);
  require_length("torque", s.torque.size(), n, 3);
  for (const ParticleField& f : s.fields) {
    if (f.name.empty() || f.name.find_first_of(":;/ ") != std::string::npos || f.components < 1)
      throw std::invalid_argument("ParticleSnapshot: field name '" + f.name + "' or its components are not valid");
    require_length(f.name.c_str(), f.values(), n, f.components);
  }
  const std::size_t cells = s.gas.cells();
  if (s.gas.porosity.size() != cells || s.gas.pressure.size() != cells || s.gas.velocity.size() != 3 * cells)
    throw std::invalid_argument("ParticleSnapshot: the gas arrays do not match the gas grid's " + std::to_string(cells) +
                                " cells");
  const std::size_t k = s.gas.turbulent_kinetic_energy.size(), mu_t = s.gas.turbulent_viscosity.size();
  if ((k != 0 || mu_t != 0) && (k != cells || mu_t != cells))
    throw std::invalid_argument("ParticleSnapshot: the turbulence arrays do not match the gas grid's " +
                                std::to_string(cells) + " cells");
}

Quat particle_rotation(const ParticleSnapshot& s, std::size_t i) {
  const Quat q{s.quaternion[4 * i], s.quaternion[4 * i + 1], s.quaternion[4 * i + 2], s.quaternion[4 * i + 3]};
  // Unit up to round-off in the solver; normalising keeps the drawn axes exactly unit length.
  return norm(q) > 0 ? normalized(q) : Quat{};
}

std::vector<double> symmetry_axes(const ParticleSnapshot& s) {
  std::vector<double> axes(3 * s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Vec3 axis = rotate(particle_rotation(s, i), Vec3{0, 0, 1});
    for (int k = 0; k < 3; ++k) axes[3 * i + k] = axis[k];
  }
  return axes;
}

std::vector<double> axes_tensors(const ParticleSnapshot& s) {
  std::vector<double> tensors(9 * s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Mat3 r = rotation_matrix(particle_rotation(s, i));
    const double full_axis[3] = {2 * s.semi_axes[3 * i], 2 * s.semi_axes[3 * i + 1], 2 * s.semi_axes[3 * i + 2]};
    for (int row = 0; row < 3; ++row) {
      for (int col = 0; col < 3; ++col) {
        double sum = 0;
        for (int k = 0; k < 3; ++k) sum += r.m[row][k] * full_axis[k] * r.m[col][k];
        tensors[9 * i + 3 * row + col] = sum;
      }
    }
  }
  return tensors;
}

// "name:components:i|f" per extra field, joined by ';'.
std::string field_list(const ParticleSnapshot& s) {
  std::string out;
  for (const ParticleField& f : s.fields)
    out += (out.empty() ? "" : ";") + f.name + ":" + std::to_string(f.components) + ":" + (f.is_integer() ? "i" : "f");
  return out;
}

struct ListedField {
  std::string name;
  int components = 1;
  bool integer = false;
};

std::vector<ListedField> parse_field_list(const std::string& list) {
  std::vector<ListedField> out;
  std::istringstream in(list);
  std::string item;
  while (std::getline(in, item, ';')) {
    const auto a = item.find(':'), b = item.rfind(':');
    if (a == std::string::npos || b == a) continue;
    out.push_back({item.substr(0, a), std::stoi(item.substr(a + 1, b - a - 1)), item.substr(b + 1) == "i"});
  }
  return out;
}

// The snapshot file's bytes, built in memory.
std::string snapshot_file_contents(const std::string& path, const ParticleSnapshot& s) {
  const hsize_t n = s.size();
  h5::FileInMemory image(path);
  h5::Node& file = image.root();
  file.write_attribute("time", s.time);
  file.write_attribute("step", s.step);
  file.write_dataset("id", {n}, s.id.data());
  file.write_dataset("shape", {n}, s.shape.data());
  file.write_dataset("coordination", {n}, s.coordination.data());
  file.write_dataset("position", {n, 3}, s.position.data());
  file.write_dataset("quaternion", {n, 4}, s.quaternion.data());
  file.write_dataset("semi_axes", {n, 3}, s.semi_axes.data());
  file.write_dataset("velocity", {n, 3}, s.velocity.data());
  file.write_dataset("angular_velocity", {n, 3}, s.angular_velocity.data());
  file.write_dataset("force", {n, 3}, s.force.data());
  file.write_dataset("torque", {n, 3}, s.torque.data());
  file.write_dataset("orientation", {n, 3}, symmetry_axes(s).data());
  file.write_dataset("axes_tensor", {n, 9}, axes_tensors(s).data());
  for (const ParticleField& f : s.fields) {
    const std::vector<hsize_t> dims = f.components == 1 ? std::vector<hsize_t>{n} : std::vector<hsize_t>{n, hsize_t(f.components)};
    if (f.is_integer())
      file.write_dataset(f.name, dims, f.integer.data());
    else
      file.write_dataset(f.name, dims, f.real.data());
  }
  if (!s.fields.empty()) file.write_text_attribute("particle_fields", field_list(s));
  if (s.gas.cells() > 0) {
    const GasSnapshotFields& g = s.gas;
    const hsize_t nx = g.nx, ny = g.ny, nz = g.nz;
    file.write_dataset("gas_porosity", {nz, ny, nx}, g.porosity.data());
    file.write_dataset("gas_pressure", {nz, ny, nx}, g.pressure.data());
    file.write_dataset("gas_velocity", {nz, ny, nx, 3}, g.velocity.data());
    if (!g.turbulent_kinetic_energy.empty()) {
      file.write_dataset("gas_turbulent_kinetic_energy", {nz, ny, nx}, g.turbulent_kinetic_energy.data());
      file.write_dataset("gas_turbulent_viscosity", {nz, ny, nx}, g.turbulent_viscosity.data());
    }
    const long long dims[3] = {g.nx, g.ny, g.nz};
    file.write_dataset("gas_grid_cells", {3}, dims);
    file.write_dataset("gas_grid_origin", {3}, g.origin);
    file.write_dataset("gas_grid_spacing", {3}, g.spacing);
  }
  return image.finish();
}

std::string data_item(const std::string& file, const char* dataset, std::size_t n, int components,
                      const char* number_type, int precision) {
  std::ostringstream out;
  out << "<DataItem Dimensions=\"" << n;
  if (components > 1) out << ' ' << components;
  out << "\" NumberType=\"" << number_type << "\" Precision=\"" << precision << "\" Format=\"HDF\">" << file << ":/"
      << dataset << "</DataItem>";
  return out.str();
}

}  // namespace

std::string snapshot_file_name(int index) {
  char digits[16];
  std::snprintf(digits, sizeof digits, "%06d", index);
  return file_prefix + std::string(digits) + file_suffix;
}

bool is_snapshot_series_file(const std::string& name) {
  return parse_snapshot_index(name) >= 0 || name == xdmf_name;
}

SnapshotWriter::SnapshotWriter(std::string directory, std::vector<Entry> entries)
    : directory_(std::move(directory)), entries_(std::move(entries)) {}

SnapshotWriter::SnapshotWriter(std::string directory) : directory_(std::move(directory)) {
  std::error_code error;
  fs::create_directories(directory_, error);
  if (error) throw std::runtime_error("cannot create snapshot directory '" + directory_ + "': " + error.message());
  for (const fs::path& path : directory_listing(directory_)) {
    const std::string name = path.filename().string();
    if (parse_snapshot_index(name) >= 0 || is_leftover_temporary(name) || name == xdmf_name) fs::remove(path);
  }
}

SnapshotWriter SnapshotWriter::resume(std::string directory, double time) {
  std::error_code error;
  fs::create_directories(directory, error);
  if (error) throw std::runtime_error("cannot create snapshot directory '" + directory + "': " + error.message());
  std::vector<Entry> kept;
  for (const fs::path& path : directory_listing(directory)) {
    const std::string name = path.filename().string();
    if (is_leftover_temporary(name)) {
      fs::remove(path);
      continue;
    }
    const int index = parse_snapshot_index(name);
    if (index < 0) continue;
    Entry entry;
    {
      const h5::Node file = h5::open_file_read(path.string());
      entry.index = index;
      entry.time = file.read_attribute<double>("time");
      entry.step = file.read_attribute<long long>("step");
      entry.particles = file.read_dataset<long long>("id").size();
      if (file.has_attribute("particle_fields")) entry.fields = file.read_text_attribute("particle_fields");
      if (file.has_child("gas_grid_cells")) {
        const auto cells = file.read_dataset<long long>("gas_grid_cells");
        const auto origin = file.read_dataset<double>("gas_grid_origin");
        const auto spacing = file.read_dataset<double>("gas_grid_spacing");
        for (int k = 0; k < 3; ++k) {
          entry.gas_cells[k] = static_cast<int>(cells.at(k));
          entry.gas_origin[k] = origin.at(k);
          entry.gas_spacing[k] = spacing.at(k);
        }
        entry.gas_turbulence = file.has_child("gas_turbulent_kinetic_energy");
      }
    }
    if (entry.time <= time) {
      kept.push_back(entry);
    } else {
      fs::remove(path);
    }
  }
  std::sort(kept.begin(), kept.end(), [](const Entry& a, const Entry& b) { return a.index < b.index; });
  SnapshotWriter writer(std::move(directory), std::move(kept));
  writer.write_xdmf();
  return writer;
}

std::string SnapshotWriter::xdmf_path() const { return (fs::path(directory_) / xdmf_name).string(); }

void SnapshotWriter::write(const ParticleSnapshot& snapshot) {
  validate(snapshot);
  const int index = entries_.empty() ? 0 : entries_.back().index + 1;
  const std::string path = (fs::path(directory_) / snapshot_file_name(index)).string();
  write_file_atomically(path, snapshot_file_contents(path, snapshot));
  Entry entry;
  entry.index = index;
  entry.time = snapshot.time;
  entry.step = snapshot.step;
  entry.particles = snapshot.size();
  entry.gas_cells[0] = snapshot.gas.nx;
  entry.gas_cells[1] = snapshot.gas.ny;
  entry.gas_cells[2] = snapshot.gas.nz;
  entry.gas_turbulence = !snapshot.gas.turbulent_kinetic_energy.empty();
  entry.fields = field_list(snapshot);
  for (int k = 0; k < 3; ++k) {
    entry.gas_origin[k] = snapshot.gas.origin[k];
    entry.gas_spacing[k] = snapshot.gas.spacing[k];
  }
  entries_.push_back(entry);
  write_xdmf();
}

void SnapshotWriter::write_xdmf() const {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out.precision(17);
  out << "<?xml version=\"1.0\" ?>\n"
      << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
      << "<Xdmf Version=\"2.0\">\n"
      << "  <Domain>\n"
      << "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const Entry& e : entries_) {
    const std::string file = snapshot_file_name(e.index);
    const std::string name = file.substr(0, file.size() - std::string(file_suffix).size());
    const bool gas = e.gas_cells[0] > 0;
    // With gas, each time is a spatial collection of the particles and the gas grid.
    if (gas)
      out << "      <Grid Name=\"" << name << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
          << "        <Time Value=\"" << e.time << "\"/>\n";
    out << "      <Grid Name=\"" << (gas ? "particles" : name) << "\" GridType=\"Uniform\">\n"
        << "        <Time Value=\"" << e.time << "\"/>\n"
        << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << e.particles
        << "\" NodesPerElement=\"1\"/>\n"
        << "        <Geometry GeometryType=\"XYZ\">\n"
        << "          " << data_item(file, "position", e.particles, 3, "Float", 8) << "\n"
        << "        </Geometry>\n";
    for (const FieldLayout& f : attribute_fields) {
      out << "        <Attribute Name=\"" << f.name << "\" AttributeType=\"" << f.attribute_type
          << "\" Center=\"Node\">\n"
          << "          " << data_item(file, f.name, e.particles, f.components, f.number_type, f.precision) << "\n"
          << "        </Attribute>\n";
    }
    for (const ListedField& f : parse_field_list(e.fields)) {
      out << "        <Attribute Name=\"" << f.name << "\" AttributeType=\"" << (f.components == 3 ? "Vector" : f.components == 1 ? "Scalar" : "Matrix")
          << "\" Center=\"Node\">\n"
          << "          " << data_item(file, f.name.c_str(), e.particles, f.components, f.integer ? "Int" : "Float", 8) << "\n"
          << "        </Attribute>\n";
    }
    out << "      </Grid>\n";
    if (gas) {
      // CoRectMesh dimensions are points, slowest (z) first; cell data has one fewer per axis.
      const std::size_t cells = static_cast<std::size_t>(e.gas_cells[0]) * e.gas_cells[1] * e.gas_cells[2];
      out << "      <Grid Name=\"gas\" GridType=\"Uniform\">\n"
          << "        <Time Value=\"" << e.time << "\"/>\n"
          << "        <Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"" << e.gas_cells[2] + 1 << ' '
          << e.gas_cells[1] + 1 << ' ' << e.gas_cells[0] + 1 << "\"/>\n"
          << "        <Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n"
          << "          <DataItem Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">"
          << e.gas_origin[2] << ' ' << e.gas_origin[1] << ' ' << e.gas_origin[0] << "</DataItem>\n"
          << "          <DataItem Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">"
          << e.gas_spacing[2] << ' ' << e.gas_spacing[1] << ' ' << e.gas_spacing[0] << "</DataItem>\n"
          << "        </Geometry>\n";
      const char* fields[5] = {"gas_porosity", "gas_pressure", "gas_velocity", "gas_turbulent_kinetic_energy",
                               "gas_turbulent_viscosity"};
      for (int k = 0; k < (e.gas_turbulence ? 5 : 3); ++k) {
        out << "        <Attribute Name=\"" << fields[k] + 4 << "\" AttributeType=\"" << (k == 2 ? "Vector" : "Scalar")
            << "\" Center=\"Cell\">\n"
            << "          " << data_item(file, fields[k], cells, k == 2 ? 3 : 1, "Float", 8) << "\n"
            << "        </Attribute>\n";
      }
      out << "      </Grid>\n"
          << "      </Grid>\n";
    }
  }
  out << "    </Grid>\n"
      << "  </Domain>\n"
      << "</Xdmf>\n";

  // ParaView may be watching the file: replace it whole, never show a half-written one.
  write_file_atomically(xdmf_path(), out.str());
}

}  // namespace fluidize
