#include "apps/packing_start.hpp"

#include <sstream>
#include <vector>

#include "apps/dem_checkpoint.hpp"
#include "io/case_file.hpp"

namespace fluidize {

namespace {

// Names and values of what a packing fixes, in one order for both cases.
struct Entry {
  std::string key;
  double value;
};

std::vector<Entry> fixed_by_packing(const CaseConfig& c) {
  std::vector<Entry> e;
  e.push_back({"particles (kinds)", static_cast<double>(c.particles.size())});
  for (std::size_t k = 0; k < c.particles.size(); ++k) {
    const std::string kind = "particles[" + std::to_string(k) + "].";
    const Shape& s = c.derived.shapes.at(k);
    e.push_back({kind + "count", static_cast<double>(c.particles[k].count)});
    e.push_back({kind + "semi_axes x", s.semi_axes.x});
    e.push_back({kind + "semi_axes y", s.semi_axes.y});
    e.push_back({kind + "semi_axes z", s.semi_axes.z});
    e.push_back({kind + "density", c.particles[k].density});
  }
  const Material& m = c.material;
  e.insert(e.end(), {{"material.youngs_modulus", m.youngs_modulus},
                     {"material.poisson_ratio", m.poisson_ratio},
                     {"material.friction", m.friction},
                     {"material.rolling_friction", m.rolling_friction},
                     {"material.normal_damping", m.normal_damping},
                     {"material.tangential_damping", m.tangential_damping},
                     {"material.hamaker_constant", m.hamaker_constant},
                     {"cohesion.h_min", c.cohesion.h_min},
                     {"cohesion.h_max (as derived)", c.derived.h_max},
                     {"cohesion.walls", c.cohesion.walls ? 1.0 : 0.0},
                     {"contact.normal", static_cast<double>(c.contact.normal)},
                     {"gravity x", c.gravity.x},
                     {"gravity y", c.gravity.y},
                     {"gravity z", c.gravity.z},
                     {"domain.width", c.domain.width},
                     {"domain.thickness", c.domain.thickness},
                     {"domain.height", c.domain.height},
                     {"domain.periodic_y", c.domain.periodic_y ? 1.0 : 0.0},
                     {"domain.lid", c.domain.lid ? 1.0 : 0.0}});
  return e;
}

}  // namespace

std::string packing_difference(const CaseConfig& packing_case, const CaseConfig& config) {
  const std::vector<Entry> a = fixed_by_packing(packing_case), b = fixed_by_packing(config);
  for (std::size_t k = 0; k < a.size() && k < b.size(); ++k) {
    if (a[k].key == b[k].key && a[k].value == b[k].value) continue;
    std::ostringstream os;
    os.precision(17);
    if (a[k].key != b[k].key)
      os << "the particle kinds (packing " << packing_case.particles.size() << ", this case "
         << config.particles.size() << ")";
    else
      os << a[k].key << " (packing " << a[k].value << ", this case " << b[k].value << ")";
    return os.str();
  }
  return a.size() == b.size() ? "" : "the particle kinds";
}

DemHostState packing_state(const Checkpoint& packing, const std::string& packing_path, const CaseConfig& config) {
  const auto source = packing.text_attributes.find("case_source");
  if (source == packing.text_attributes.end())
    throw PackingMismatch(packing_path +
                          ": the checkpoint does not carry the case it was poured with (written by an older "
                          "Fluidize); pour the packing again");
  CaseConfig packing_case;
  try {
    packing_case = parse_case(source->second, packing_path + " (its case)");
  } catch (const CaseFileError& e) {
    throw PackingMismatch(std::string("the packing's own case no longer reads: ") + e.what());
  }
  const std::string difference = packing_difference(packing_case, config);
  if (!difference.empty())
    throw PackingMismatch(packing_path + ": the packing differs from this case in " + difference +
                          "; a packing serves the cases with its particles, shapes, material, cohesion, gravity "
                          "and box");
  DemHostState state = from_checkpoint(packing);
  state.step = 0;
  state.time = 0;
  // A new run, with its own time step and guard: the pour's impacts are not its own.
  state.max_approach_speed = 0;
  return state;
}

}  // namespace fluidize
