// Case files: every key lands in the right field, defaults fill the rest, and each kind of
// bad input is reported with its key path and reason (never a crash).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>

#include "io/case_file.hpp"
#include "kernels/laws/van_der_waals.hpp"

namespace {

using fluidize::CaseConfig;
using fluidize::CaseFileError;
using fluidize::parse_case;

// The smallest valid case: the required keys only.
const std::string kMinimal = R"(particles:
  - count: 100
    diameter: 1.0e-3
    aspect_ratio: 2
domain:
  width: 0.02
  thickness: 0.006
  height: 0.2
time:
  end_time: 0.5
)";

// kMinimal with one unique piece of text replaced (a typo in the test fails loudly).
std::string with(const std::string& from, const std::string& to, std::string text = kMinimal) {
  const auto at = text.find(from);
  if (at == std::string::npos || text.find(from, at + 1) != std::string::npos) {
    ADD_FAILURE() << "'" << from << "' is not a unique part of the test case";
    return text;
  }
  return text.replace(at, from.size(), to);
}

// The message of the CaseFileError that parsing throws, or "" (with a failure) if none.
std::string error_of(const std::string& yaml) {
  try {
    parse_case(yaml, "case.yaml");
  } catch (const CaseFileError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << yaml;
  return "";
}

#define EXPECT_ERROR(yaml, expected) EXPECT_EQ(error_of(yaml), std::string(expected))
#define EXPECT_ERROR_HAS(yaml, fragment) \
  EXPECT_NE(error_of(yaml).find(fragment), std::string::npos) << error_of(yaml)

TEST(CaseFile, FullFileMapsEveryKey) {
  const std::string text = R"(name: full
seed: 18446744073709551615
particles:
  - count: 5
    diameter: 2.0e-3
    aspect_ratio: 0.5
    density: 2500
  - count: 7
    semi_axes: [1.0e-3, 1.0e-3, 2.0e-3]
material:
  youngs_modulus: 2.0e8
  poisson_ratio: 0.25
  friction: 0.4
  rolling_friction: 1.0e-5
  normal_damping: 0.2
  tangential_damping: 0.1
  hamaker_constant: 2.1e-21
domain:
  width: 0.05
  thickness: 0.02
  height: 0.3
  periodic_y: false
  lid: yes
gravity: [0.5, -0.25, -9.0]
insertion:
  region_bottom: 0.01
  region_top: 0.2
  initial_speed: 0.3
  max_attempts_per_particle: 77
settle:
  enabled: false
  max_kinetic_energy_per_weight: 2.0e-7
  max_velocity: 1.0e-3
  min_time: 0.25
  check_interval: 0.02
time:
  dt: 1.0e-6
  safety_factor: 0.1
  end_time: 2.5
output:
  snapshot_interval: 0.5
  timeseries_interval: 0.05
  checkpoint_interval: 1.5
  progress_interval: 7
neighbor:
  skin: 0.25
contact:
  normal: minimum_translation
guard:
  max_overlap_fraction: 0.02
cohesion:
  h_min: 2.0e-9
  h_max: 5.0e-8
  walls: false
)";
  const CaseConfig c = parse_case(text, "full.yaml");
  EXPECT_EQ(c.name, "full");
  EXPECT_EQ(c.seed, 18446744073709551615ull);
  ASSERT_EQ(c.particles.size(), 2u);
  EXPECT_EQ(c.particles[0].count, 5);
  EXPECT_EQ(c.particles[0].diameter, 2.0e-3);
  EXPECT_EQ(c.particles[0].aspect_ratio, 0.5);
  EXPECT_EQ(c.particles[0].density, 2500);
  EXPECT_FALSE(c.particles[0].semi_axes.has_value());
  EXPECT_EQ(c.particles[1].count, 7);
  ASSERT_TRUE(c.particles[1].semi_axes.has_value());
  EXPECT_EQ(c.particles[1].semi_axes->z, 2.0e-3);
  EXPECT_EQ(c.particles[1].density, 1349.5);
  EXPECT_EQ(c.material.youngs_modulus, 2.0e8);
  EXPECT_EQ(c.material.poisson_ratio, 0.25);
  EXPECT_EQ(c.material.friction, 0.4);
  EXPECT_EQ(c.material.rolling_friction, 1.0e-5);
  EXPECT_EQ(c.material.normal_damping, 0.2);
  EXPECT_EQ(c.material.tangential_damping, 0.1);
  EXPECT_EQ(c.material.hamaker_constant, 2.1e-21);
  EXPECT_EQ(c.domain.width, 0.05);
  EXPECT_EQ(c.domain.thickness, 0.02);
  EXPECT_EQ(c.domain.height, 0.3);
  EXPECT_FALSE(c.domain.periodic_y);
  EXPECT_TRUE(c.domain.lid);
  EXPECT_EQ(c.gravity.x, 0.5);
  EXPECT_EQ(c.gravity.y, -0.25);
  EXPECT_EQ(c.gravity.z, -9.0);
  EXPECT_EQ(c.insertion.region_bottom, 0.01);
  EXPECT_EQ(c.insertion.region_top, 0.2);
  EXPECT_EQ(c.insertion.initial_speed, 0.3);
  EXPECT_EQ(c.insertion.max_attempts_per_particle, 77);
  EXPECT_FALSE(c.settle.enabled);
  EXPECT_EQ(c.settle.max_kinetic_energy_per_weight, 2.0e-7);
  EXPECT_EQ(c.settle.max_velocity, 1.0e-3);
  EXPECT_EQ(c.settle.min_time, 0.25);
  EXPECT_EQ(c.settle.check_interval, 0.02);
  ASSERT_TRUE(c.time.dt.has_value());
  EXPECT_EQ(*c.time.dt, 1.0e-6);
  EXPECT_EQ(c.time.safety_factor, 0.1);
  EXPECT_EQ(c.time.end_time, 2.5);
  EXPECT_EQ(c.output.snapshot_interval, 0.5);
  EXPECT_EQ(c.output.timeseries_interval, 0.05);
  EXPECT_EQ(c.output.checkpoint_interval, 1.5);
  EXPECT_EQ(c.output.progress_interval, 7);
  EXPECT_EQ(c.neighbor.skin, 0.25);
  EXPECT_EQ(c.contact.normal, fluidize::ContactNormal::minimum_translation);
  EXPECT_EQ(c.guard.max_overlap_fraction, 0.02);
  EXPECT_EQ(c.cohesion.h_min, 2.0e-9);
  ASSERT_TRUE(c.cohesion.h_max.has_value());
  EXPECT_EQ(*c.cohesion.h_max, 5.0e-8);
  EXPECT_FALSE(c.cohesion.walls);
  EXPECT_EQ(c.source_text, text);
}

TEST(CaseFile, DefaultsFillWhatIsNotGiven) {
  const CaseConfig c = parse_case(kMinimal, "min.yaml");
  const CaseConfig d;
  const fluidize::ParticleKindConfig kind;
  const fluidize::Material m;
  EXPECT_EQ(c.name, "");
  EXPECT_EQ(c.seed, d.seed);
  ASSERT_EQ(c.particles.size(), 1u);
  EXPECT_EQ(c.particles[0].density, kind.density);
  EXPECT_EQ(c.material.youngs_modulus, m.youngs_modulus);
  EXPECT_EQ(c.material.poisson_ratio, m.poisson_ratio);
  EXPECT_EQ(c.material.friction, m.friction);
  EXPECT_EQ(c.material.rolling_friction, m.rolling_friction);
  EXPECT_EQ(c.material.normal_damping, m.normal_damping);
  EXPECT_EQ(c.material.tangential_damping, m.tangential_damping);
  EXPECT_EQ(c.material.hamaker_constant, m.hamaker_constant);
  EXPECT_EQ(c.domain.periodic_y, d.domain.periodic_y);
  EXPECT_EQ(c.domain.lid, d.domain.lid);
  EXPECT_EQ(c.gravity.z, -9.81);
  EXPECT_EQ(c.gravity.x, 0.0);
  EXPECT_EQ(c.insertion.region_bottom, d.insertion.region_bottom);
  EXPECT_EQ(c.insertion.region_top, d.insertion.region_top);
  EXPECT_EQ(c.insertion.initial_speed, d.insertion.initial_speed);
  EXPECT_EQ(c.insertion.max_attempts_per_particle, d.insertion.max_attempts_per_particle);
  EXPECT_EQ(c.settle.enabled, d.settle.enabled);
  EXPECT_EQ(c.settle.max_kinetic_energy_per_weight, d.settle.max_kinetic_energy_per_weight);
  EXPECT_EQ(c.settle.max_velocity, d.settle.max_velocity);
  EXPECT_EQ(c.settle.min_time, d.settle.min_time);
  EXPECT_EQ(c.settle.check_interval, d.settle.check_interval);
  EXPECT_FALSE(c.time.dt.has_value());
  EXPECT_EQ(c.time.safety_factor, d.time.safety_factor);
  EXPECT_EQ(c.time.end_time, 0.5);
  EXPECT_EQ(c.output.snapshot_interval, d.output.snapshot_interval);
  EXPECT_EQ(c.output.timeseries_interval, d.output.timeseries_interval);
  EXPECT_EQ(c.output.checkpoint_interval, d.output.checkpoint_interval);
  EXPECT_EQ(c.output.progress_interval, d.output.progress_interval);
  EXPECT_EQ(c.neighbor.skin, d.neighbor.skin);
  EXPECT_EQ(c.contact.normal, fluidize::ContactNormal::geometric_potential);
  EXPECT_EQ(c.guard.max_overlap_fraction, d.guard.max_overlap_fraction);
  EXPECT_EQ(c.cohesion.h_min, 1e-9);  // the seed's
  EXPECT_FALSE(c.cohesion.h_max.has_value());
  EXPECT_EQ(c.cohesion.cutoff_weight_fraction, 0.01);
  EXPECT_TRUE(c.cohesion.walls);
  // aspect_ratio defaults to a sphere when only the diameter is given.
  EXPECT_EQ(parse_case(with("    aspect_ratio: 2\n", ""), "x").particles[0].aspect_ratio, 1.0);
  // An empty section means all of its defaults.
  EXPECT_EQ(parse_case(kMinimal + "material:\n", "x").material.friction, m.friction);
}

TEST(CaseFile, SemiAxesDeriveDiameterAndAspectRatio) {
  // A general ellipsoid: d_p = 2 (abc)^(1/3), aspect ratio c / a.
  const auto general = parse_case(
      with("    diameter: 1.0e-3\n    aspect_ratio: 2\n", "    semi_axes: [0.4e-3, 0.5e-3, 0.8e-3]\n"), "x");
  EXPECT_NEAR(general.particles[0].diameter, 2 * std::cbrt(0.4e-3 * 0.5e-3 * 0.8e-3), 1e-18);
  EXPECT_NEAR(general.particles[0].aspect_ratio, 2.0, 1e-14);
  // The spheroid of d_p = 1 mm, alpha = 3 written out as semi-axes gives d_p and alpha back.
  const double r_e = 0.5e-3 * std::pow(3.0, -1.0 / 3.0);
  const double r_p = 0.5e-3 * std::pow(3.0, 2.0 / 3.0);
  char axes[128];
  std::snprintf(axes, sizeof axes, "    semi_axes: [%.17g, %.17g, %.17g]\n", r_e, r_e, r_p);
  const auto spheroid = parse_case(with("    diameter: 1.0e-3\n    aspect_ratio: 2\n", axes), "x");
  EXPECT_NEAR(spheroid.particles[0].diameter, 1.0e-3, 1e-15);
  EXPECT_NEAR(spheroid.particles[0].aspect_ratio, 3.0, 1e-12);
}

TEST(CaseFile, YamlSyntaxErrorNamesTheLine) {
  // Line 7 is indented deeper than its siblings.
  const std::string bad = with("  thickness: 0.006\n", "   thickness: 0.006\n");
  const std::string msg = error_of(bad);
  EXPECT_EQ(msg.rfind("case.yaml: line 7, column ", 0), 0u) << msg;
  EXPECT_NE(msg.find("YAML syntax error"), std::string::npos) << msg;
  EXPECT_ERROR_HAS(kMinimal + "gravity: [0, 0, -9.81\n", "YAML syntax error");
}

TEST(CaseFile, TabsAndStrayCommasAreSyntaxErrors) {
  EXPECT_ERROR_HAS(with("  width: 0.02\n", "\t width: 0.02\n"), "(YAML indents with spaces, not tabs)");
  // yaml-cpp 0.7 alone would loop forever, allocating, on these.
  EXPECT_ERROR(",\n", "case.yaml: line 1, column 1: YAML syntax error: unexpected ','");
  EXPECT_ERROR("# a comment\n,# another\n" + kMinimal,
               "case.yaml: line 2, column 1: YAML syntax error: unexpected ','");
  EXPECT_ERROR("- 1\n,\n", "case.yaml: line 2, column 1: YAML syntax error: unexpected ','");
  EXPECT_ERROR("- a: x\n  b:\n    (c in (1,\n\"d\",\n    \"e\"\n    )  )\n",
               "case.yaml: line 4, column 4: YAML syntax error: unexpected ','");
}

TEST(CaseFile, UnknownKeysAtEveryLevelSuggestTheClosest) {
  EXPECT_ERROR(kMinimal + "material:\n  youngs_moduls: 1e7\n",
               "case.yaml: material.youngs_moduls: unknown key (did you mean 'youngs_modulus'?)");
  EXPECT_ERROR(kMinimal + "gravty: [0, 0, -9.81]\n",
               "case.yaml: gravty: unknown key (did you mean 'gravity'?)");
  EXPECT_ERROR(with("  width: 0.02\n", "  widht: 0.02\n"),
               "case.yaml: domain.widht: unknown key (did you mean 'width'?)");
  EXPECT_ERROR(with("    aspect_ratio: 2\n", "    aspectRatio: 2\n"),
               "case.yaml: particles[0].aspectRatio: unknown key (did you mean 'aspect_ratio'?)");
  EXPECT_ERROR(kMinimal + "neighbor:\n  cutoff: 0.1\n",
               "case.yaml: neighbor.cutoff: unknown key (known keys: skin)");
  EXPECT_ERROR(
      kMinimal + "source_text: abc\n",
      "case.yaml: source_text: unknown key (known keys: name, seed, particles, material, domain, gravity, "
      "insertion, settle, time, output, neighbor, contact, guard, cohesion, gas)");
  EXPECT_ERROR(kMinimal + "time:\n  dt: 1e-6\n", "case.yaml: time: duplicate key (first given on line 9)");
}

TEST(CaseFile, WrongTypesAreNamed) {
  EXPECT_ERROR(with("width: 0.02", "width: wide"), "case.yaml: domain.width: expected a number, got 'wide'");
  EXPECT_ERROR(with("width: 0.02", "width: '0.02'"),
               "case.yaml: domain.width: expected a number, got the quoted text '0.02' (remove the quotes)");
  EXPECT_ERROR(with("width: 0.02", "width: [0.02]"),
               "case.yaml: domain.width: expected a number, got a list");
  EXPECT_ERROR(with("width: 0.02", "width:"),
               "case.yaml: domain.width: expected a number, got nothing (an empty value)");
  EXPECT_ERROR(
      with("  - count: 100\n", "    count: 100\n", with("particles:\n", "particles:\n  kind:\n")),
      "case.yaml: particles: expected a list of particle kinds (each starting with '- '), got a map");
  EXPECT_ERROR(kMinimal + "material: [1, 2]\n", "case.yaml: material: expected a map of keys, got a list");
  EXPECT_ERROR(with("count: 100", "count: 2.5"),
               "case.yaml: particles[0].count: must be an integer, got 2.5");
  EXPECT_ERROR(with("count: 100", "count: many"),
               "case.yaml: particles[0].count: expected an integer, got 'many'");
  EXPECT_ERROR(kMinimal + "seed: -3\n", "case.yaml: seed: must be a non-negative integer, got -3");
  EXPECT_ERROR(kMinimal + "gravity: [0, -9.81]\n",
               "case.yaml: gravity: expected a list of 3 numbers [x, y, z], got a list of 2 items");
  EXPECT_ERROR(kMinimal + "gravity: [0, 0, down]\n", "case.yaml: gravity[2]: expected a number, got 'down'");
  EXPECT_ERROR(with("  height: 0.2\n", "  height: 0.2\n  periodic_y: maybe\n"),
               "case.yaml: domain.periodic_y: expected true or false, got 'maybe'");
  EXPECT_ERROR(kMinimal + "name: [a, b]\n", "case.yaml: name: expected a text, got a list");
  EXPECT_ERROR("- 1\n- 2\n", "case.yaml: (top level): expected a map of keys, got a list");
  EXPECT_ERROR(with("  - count: 100\n", "  - 100\n  - count: 100\n"),
               "case.yaml: particles[0]: expected a map of keys, got '100'");
}

TEST(CaseFile, NonFiniteNumbersAreRejected) {
  EXPECT_ERROR(with("end_time: 0.5", "end_time: .inf"),
               "case.yaml: time.end_time: must be a finite number, got .inf");
  EXPECT_ERROR(with("width: 0.02", "width: .NaN"),
               "case.yaml: domain.width: must be a finite number, got .NaN");
  EXPECT_ERROR(with("width: 0.02", "width: nan"),
               "case.yaml: domain.width: must be a finite number, got nan");
  EXPECT_ERROR(kMinimal + "gravity: [0, 0, -1e999]\n",
               "case.yaml: gravity[2]: must be a finite number, got -1e999");
}

TEST(CaseFile, OutOfRangeValuesAreNamed) {
  const std::string two_kinds = with("    aspect_ratio: 2\n",
                                     "    aspect_ratio: 2\n  - count: 1\n    diameter: 1e-3\n"
                                     "    aspect_ratio: 12\n");
  EXPECT_ERROR(two_kinds, "case.yaml: particles[1].aspect_ratio: must be between 0.1 and 10, got 12");
  EXPECT_ERROR(with("aspect_ratio: 2", "aspect_ratio: 0.05"),
               "case.yaml: particles[0].aspect_ratio: must be between 0.1 and 10, got 0.05");
  EXPECT_ERROR(with("diameter: 1.0e-3", "diameter: 0"),
               "case.yaml: particles[0].diameter: must be positive, got 0");
  EXPECT_ERROR(with("    diameter: 1.0e-3\n    aspect_ratio: 2\n", "    semi_axes: [1e-3, 0, 1e-3]\n"),
               "case.yaml: particles[0].semi_axes[1]: must be positive, got 0");
  EXPECT_ERROR(with("    diameter: 1.0e-3\n    aspect_ratio: 2\n", "    semi_axes: [1e-4, 1e-3, 1.1e-3]\n"),
               "case.yaml: particles[0].semi_axes: the largest semi-axis may be at most 10 times the "
               "smallest, got 11");
  EXPECT_ERROR(with("  height: 0.2\n", "  height: -0.2\n"),
               "case.yaml: domain.height: must be positive, got -0.2");
  EXPECT_ERROR(with("    aspect_ratio: 2\n", "    aspect_ratio: 2\n    density: 0\n"),
               "case.yaml: particles[0].density: must be positive, got 0");
  EXPECT_ERROR(kMinimal + "material:\n  youngs_modulus: 0\n",
               "case.yaml: material.youngs_modulus: must be positive, got 0");
  EXPECT_ERROR(kMinimal + "material:\n  poisson_ratio: 0.5\n",
               "case.yaml: material.poisson_ratio: must be > 0 and < 0.5, got 0.5");
  EXPECT_ERROR(kMinimal + "material:\n  poisson_ratio: 0\n",
               "case.yaml: material.poisson_ratio: must be > 0 and < 0.5, got 0");
  EXPECT_ERROR(kMinimal + "material:\n  friction: -0.1\n",
               "case.yaml: material.friction: must be >= 0, got -0.1");
  EXPECT_ERROR(kMinimal + "material:\n  normal_damping: 1.5\n",
               "case.yaml: material.normal_damping: must be between 0 and 1, got 1.5");
  EXPECT_ERROR(kMinimal + "material:\n  tangential_damping: -0.01\n",
               "case.yaml: material.tangential_damping: must be between 0 and 1, got -0.01");
  EXPECT_ERROR(kMinimal + "material:\n  hamaker_constant: -1e-21\n",
               "case.yaml: material.hamaker_constant: must be >= 0, got -1e-21");
  EXPECT_ERROR(with("count: 100", "count: 0"),
               "case.yaml: particles[0].count: must be between 1 and 50000000, got 0");
  EXPECT_ERROR(with("count: 100", "count: 99999999999999999999"),
               "case.yaml: particles[0].count: must be between 1 and 50000000, got 99999999999999999999");
  EXPECT_ERROR(
      with("count: 100", "count: 30000000",
           with("    aspect_ratio: 2\n", "    aspect_ratio: 2\n  - count: 20000001\n    diameter: 1e-3\n")),
      "case.yaml: particles: the total count must be at most 50000000, got 50000001");
  EXPECT_ERROR(with("end_time: 0.5", "end_time: 0.5\n  dt: 0"),
               "case.yaml: time.dt: must be positive, got 0");
  EXPECT_ERROR(with("end_time: 0.5", "end_time: 0"), "case.yaml: time.end_time: must be positive, got 0");
  EXPECT_ERROR(with("end_time: 0.5", "end_time: 0.5\n  safety_factor: 1.5"),
               "case.yaml: time.safety_factor: must be > 0 and <= 1, got 1.5");
  EXPECT_ERROR(with("end_time: 0.5", "end_time: 0.5\n  safety_factor: 0"),
               "case.yaml: time.safety_factor: must be > 0 and <= 1, got 0");
  EXPECT_ERROR(with("end_time: 0.5", "end_time: 0.5\n  approach_speed: 0"),
               "case.yaml: time.approach_speed: must be > 0 and <= 1000, got 0");
  EXPECT_ERROR(with("end_time: 0.5", "end_time: 0.5\n  approach_speed: fast"),
               "case.yaml: time.approach_speed: expected a speed in m/s or gas, got 'fast'");
  EXPECT_ERROR(with("end_time: 0.5", "end_time: 0.5\n  approach_speed: gas"),
               "case.yaml: time.approach_speed: 'gas' takes the speed from the gas section, and this case has none");
  EXPECT_ERROR(kMinimal + "output:\n  snapshot_interval: -1\n",
               "case.yaml: output.snapshot_interval: must be >= 0, got -1");
  EXPECT_ERROR(kMinimal + "settle:\n  check_interval: -0.01\n",
               "case.yaml: settle.check_interval: must be >= 0, got -0.01");
  EXPECT_ERROR(kMinimal + "neighbor:\n  skin: 0\n", "case.yaml: neighbor.skin: must be > 0 and <= 1, got 0");
  EXPECT_ERROR(kMinimal + "contact:\n  normal: line_of_centres\n",
               "case.yaml: contact.normal: must be minimum_translation or geometric_potential, got 'line_of_centres'");
  EXPECT_ERROR(kMinimal + "contact:\n  normals: geometric_potential\n",
               "case.yaml: contact.normals: unknown key (did you mean 'normal'?)");
  EXPECT_ERROR(kMinimal + "neighbor:\n  skin: 1.01\n",
               "case.yaml: neighbor.skin: must be > 0 and <= 1, got 1.01");
  EXPECT_ERROR(kMinimal + "guard:\n  max_overlap_fraction: 0\n",
               "case.yaml: guard.max_overlap_fraction: must be > 0 and <= 1, got 0");
  EXPECT_ERROR(kMinimal + "insertion:\n  max_attempts_per_particle: 0\n",
               "case.yaml: insertion.max_attempts_per_particle: must be at least 1, got 0");
  // The edges of the allowed ranges are accepted.
  EXPECT_NO_THROW(parse_case(with("aspect_ratio: 2", "aspect_ratio: 0.1"), "x"));
  EXPECT_NO_THROW(parse_case(kMinimal + "material:\n  normal_damping: 1\n  friction: 0\n", "x"));
  EXPECT_NO_THROW(parse_case(kMinimal + "neighbor:\n  skin: 1\n", "x"));
}

// kMinimal's spheroid (d_p = 1 mm, alpha = 2) has r_e = 0.5 mm x 2^(-1/3) = 0.39685 mm: the
// cut-offs may be at most a tenth of that.
TEST(CaseFile, CohesionKeysAreChecked) {
  const auto cohesion = [](const std::string& body) { return kMinimal + "cohesion:\n" + body; };
  EXPECT_DOUBLE_EQ(parse_case(cohesion("  cutoff_weight_fraction: 0.05\n"), "x").cohesion.cutoff_weight_fraction, 0.05);
  EXPECT_ERROR(cohesion("  hmax: 1e-7\n"), "case.yaml: cohesion.hmax: unknown key (did you mean 'h_max'?)");
  EXPECT_ERROR(cohesion("  wall: true\n"), "case.yaml: cohesion.wall: unknown key (did you mean 'walls'?)");
  EXPECT_ERROR(kMinimal + "cohesion: 1e-9\n", "case.yaml: cohesion: expected a map of keys, got '1e-9'");
  EXPECT_ERROR(cohesion("  h_min: one\n"), "case.yaml: cohesion.h_min: expected a number, got 'one'");
  EXPECT_ERROR(cohesion("  walls: 1e-9\n"), "case.yaml: cohesion.walls: expected true or false, got '1e-9'");
  EXPECT_ERROR(cohesion("  h_min: 0\n"), "case.yaml: cohesion.h_min: must be positive, got 0");
  EXPECT_ERROR(cohesion("  h_max: -1e-8\n"), "case.yaml: cohesion.h_max: must be positive, got -1e-8");
  EXPECT_ERROR(cohesion("  h_max: .inf\n"), "case.yaml: cohesion.h_max: must be a finite number, got .inf");
  EXPECT_ERROR(cohesion("  cutoff_weight_fraction: 0\n"),
               "case.yaml: cohesion.cutoff_weight_fraction: must be > 0 and <= 1, got 0");
  EXPECT_ERROR(cohesion("  cutoff_weight_fraction: 1.5\n"),
               "case.yaml: cohesion.cutoff_weight_fraction: must be > 0 and <= 1, got 1.5");
  EXPECT_ERROR(cohesion("  h_max: 1e-7\n  cutoff_weight_fraction: 0.01\n"),
               "case.yaml: cohesion.cutoff_weight_fraction: give either h_max or cutoff_weight_fraction (which "
               "derives h_max), not both");
  EXPECT_ERROR(cohesion("  h_max: 1e-9\n"),
               "case.yaml: cohesion.h_max: must be above cohesion.h_min = 1e-09 m, got 1e-09");
  EXPECT_ERROR(cohesion("  h_min: 2e-9\n  h_max: 1.5e-9\n"),
               "case.yaml: cohesion.h_max: must be above cohesion.h_min = 2e-09 m, got 1.5e-09");
  EXPECT_ERROR(cohesion("  h_max: 4e-5\n"),
               "case.yaml: cohesion.h_max: must be at most 0.1 x the smallest particle semi-axis (0.1 x "
               "0.00039685 = 3.9685e-05 m), got 4e-05");
  EXPECT_ERROR(cohesion("  h_min: 4e-5\n"),
               "case.yaml: cohesion.h_min: must be at most 0.1 x the smallest particle semi-axis (0.1 x "
               "0.00039685 = 3.9685e-05 m), got 4e-05");
  // The thinnest kind sets the bound: an added oblate kind (r_p = 0.5 mm x 0.25^(2/3)) lowers it.
  EXPECT_ERROR_HAS(with("    aspect_ratio: 2\n", "    aspect_ratio: 2\n  - count: 1\n    diameter: 1e-3\n"
                                                   "    aspect_ratio: 0.25\n") +
                       "cohesion:\n  h_max: 3e-5\n",
                   "cohesion.h_max: must be at most 0.1 x the smallest particle semi-axis (0.1 x 0.000198425");
  // Edges accepted: h_max just at the bound and just above h_min, a fraction of 1.
  EXPECT_NO_THROW(parse_case(cohesion("  h_max: 3.9e-5\n"), "x"));
  EXPECT_NO_THROW(parse_case(cohesion("  h_min: 1e-9\n  h_max: 1.000001e-9\n"), "x"));
  EXPECT_NO_THROW(parse_case(cohesion("  cutoff_weight_fraction: 1\n  walls: off\n"), "x"));
}

TEST(CaseFile, MissingRequiredKeysAreNamed) {
  EXPECT_ERROR(with("particles:\n  - count: 100\n    diameter: 1.0e-3\n    aspect_ratio: 2\n", ""),
               "case.yaml: particles: required key missing (a list of particle kinds)");
  EXPECT_ERROR(
      with("particles:\n  - count: 100\n    diameter: 1.0e-3\n    aspect_ratio: 2\n", "particles: []\n"),
      "case.yaml: particles: must list at least one particle kind");
  EXPECT_ERROR(with("  - count: 100\n    diameter", "  - diameter"),
               "case.yaml: particles[0].count: required key missing");
  EXPECT_ERROR(with("  width: 0.02\n", ""), "case.yaml: domain.width: required key missing");
  EXPECT_ERROR(with("time:\n  end_time: 0.5\n", ""),
               "case.yaml: time: required key missing (needs end_time)");
  EXPECT_ERROR(with("  end_time: 0.5\n", "  safety_factor: 0.5\n"),
               "case.yaml: time.end_time: required key missing");
  EXPECT_ERROR(with("domain:\n  width: 0.02\n  thickness: 0.006\n  height: 0.2\n", ""),
               "case.yaml: domain: required key missing (needs width, thickness and height)");
  EXPECT_ERROR("",
               "case.yaml: (top level): the file holds no settings; a case needs at least particles, domain "
               "and time");
  EXPECT_ERROR(kMinimal + "---\n" + kMinimal,
               "case.yaml: (top level): holds 2 YAML documents (separated by '---'); a case file holds one");
}

TEST(CaseFile, InconsistentShapeKeys) {
  const std::string both = "    semi_axes: [1e-3, 1e-3, 2e-3]\n";
  EXPECT_ERROR(
      with("    aspect_ratio: 2\n", both),
      "case.yaml: particles[0].semi_axes: give either semi_axes or diameter (with aspect_ratio), not both");
  EXPECT_ERROR(
      with("    diameter: 1.0e-3\n", both),
      "case.yaml: particles[0].semi_axes: give either semi_axes or diameter (with aspect_ratio), not both");
  EXPECT_ERROR(with("    diameter: 1.0e-3\n", ""),
               "case.yaml: particles[0].diameter: required key missing (give diameter, with an optional "
               "aspect_ratio, or semi_axes)");
}

// Largest tip-to-tip length of kMinimal's spheroid (d_p = 1 mm, alpha = 2): 2 r_p.
double minimal_particle_length() { return 1e-3 * std::pow(2.0, 2.0 / 3.0); }

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string thickness(double t) { return with("thickness: 0.006", "thickness: " + num(t)); }

TEST(CaseFile, PeriodicThicknessMustHoldTwoCutoffs) {
  const double limit = 2 * (minimal_particle_length() + 0.1 * 1e-3);  // skin 0.1 d_p
  EXPECT_NO_THROW(parse_case(thickness(1.001 * limit), "x"));
  EXPECT_ERROR_HAS(
      thickness(0.999 * limit),
      "case.yaml: domain.thickness: the periodic thickness must exceed 2 x (largest particle length + "
      "skin) = 2 x (0.0015874 + 0.0001) = 0.0033748 m, got ");
  // A larger skin raises the limit.
  EXPECT_ERROR_HAS(thickness(1.001 * limit) + "neighbor:\n  skin: 0.2\n", "periodic thickness must exceed");
  // With walls in y the thickness needs two particle lengths only.
  const double walled = 2 * minimal_particle_length();
  const std::string walls = "  periodic_y: false\n";
  EXPECT_NO_THROW(
      parse_case(with("  height: 0.2\n", "  height: 0.2\n" + walls, thickness(1.001 * walled)), "x"));
  EXPECT_ERROR_HAS(with("  height: 0.2\n", "  height: 0.2\n" + walls, thickness(0.999 * walled)),
                   "case.yaml: domain.thickness: must be at least 2 particle lengths");
}

TEST(CaseFile, WidthMustHoldTwoParticleLengths) {
  const double limit = 2 * minimal_particle_length();
  EXPECT_NO_THROW(parse_case(with("width: 0.02", "width: " + num(1.001 * limit)), "x"));
  EXPECT_ERROR_HAS(
      with("width: 0.02", "width: " + num(0.999 * limit)),
      "case.yaml: domain.width: must be at least 2 particle lengths (2 x 0.0015874 = 0.0031748 m), got ");
}

TEST(CaseFile, InsertionRegionMustLieInTheDomain) {
  EXPECT_ERROR(
      kMinimal + "insertion:\n  region_bottom: 0.2\n",
      "case.yaml: insertion.region_bottom: must lie inside the domain (below domain.height = 0.2), got 0.2");
  EXPECT_ERROR(
      kMinimal + "insertion:\n  region_bottom: 0.01\n  region_top: 0.25\n",
      "case.yaml: insertion.region_top: must lie inside the domain (at most domain.height = 0.2), got 0.25");
  EXPECT_ERROR(
      kMinimal + "insertion:\n  region_bottom: 0.05\n  region_top: 0.05\n",
      "case.yaml: insertion.region_top: must be above insertion.region_bottom = 0.05 (or 0 for automatic), "
      "got 0.05");
  EXPECT_ERROR(
      kMinimal + "insertion:\n  region_bottom: 0.05\n  region_top: 0.03\n",
      "case.yaml: insertion.region_top: must be above insertion.region_bottom = 0.05 (or 0 for automatic), "
      "got 0.03");
  EXPECT_ERROR_HAS(
      kMinimal + "insertion:\n  region_bottom: 0.05\n  region_top: 0.0505\n",
      "case.yaml: insertion.region_top: the insertion region must be at least one particle length");
  EXPECT_ERROR(kMinimal + "insertion:\n  region_bottom: -0.01\n",
               "case.yaml: insertion.region_bottom: must be >= 0, got -0.01");
  // region_top 0 means "as tall as needed", whatever region_bottom is.
  EXPECT_NO_THROW(parse_case(kMinimal + "insertion:\n  region_bottom: 0.1\n  region_top: 0\n", "x"));
  EXPECT_NO_THROW(parse_case(kMinimal + "insertion:\n  region_bottom: 0.1\n  region_top: 0.2\n", "x"));
}

TEST(CaseFile, SettlingNeedsGravity) {
  EXPECT_ERROR(
      kMinimal + "gravity: [0, 0, 0]\n",
      "case.yaml: gravity: is zero while settle.enabled is true, so the particles would never settle (give a "
      "gravity or set settle.enabled: false)");
  EXPECT_NO_THROW(parse_case(kMinimal + "gravity: [0, 0, 0]\nsettle:\n  enabled: false\n", "x"));
  EXPECT_NO_THROW(parse_case(kMinimal + "gravity: [1e-3, 0, 0]\n", "x"));
}

TEST(CaseFile, GasSectionIsReadAndChecked) {
  // kMinimal: 20 x 6 x 200 mm box, prolates (alpha 2, d_p 1 mm) 1.59 mm long.
  const std::string gas = kMinimal + "gas:\n  cells: [4, 1, 40]\n  superficial_velocity: 0.5\n";
  const CaseConfig c = parse_case(gas + "  drag_law: ergun_wen_yu\n  start: immediately\n", "x");
  EXPECT_TRUE(c.gas.enabled);
  EXPECT_EQ(c.gas.cells_x, 4);
  EXPECT_EQ(c.gas.cells_y, 1);
  EXPECT_EQ(c.gas.cells_z, 40);
  EXPECT_EQ(c.gas.superficial_velocity, 0.5);
  EXPECT_EQ(c.gas.drag_law, fluidize::DragLaw::ergun_wen_yu);
  EXPECT_EQ(c.gas.start, fluidize::GasStart::immediately);
  EXPECT_FALSE(parse_case(kMinimal, "x").gas.enabled);

  EXPECT_ERROR(kMinimal + "gas:\n  superficial_velocity: 0.5\n",
               "case.yaml: gas.cells: required key missing ([nx, ny, nz]: cells across width, thickness and height)");
  EXPECT_ERROR(kMinimal + "gas:\n  cells: [4.5, 1, 40]\n",
               "case.yaml: gas.cells: the x (width) count must be a whole number >= 2, got 4.5");
  EXPECT_ERROR(kMinimal + "gas:\n  cells: [4, 1, 1]\n",
               "case.yaml: gas.cells: the z (height) count must be a whole number >= 2, got 1");
  EXPECT_ERROR(kMinimal + "gas:\n  cells: [16, 1, 40]\n",
               "case.yaml: gas.cells: cells of 0.00125 m are narrower than the longest particle (0.0015874 m); a "
               "particle must fit in a cell (the seed uses cells of 3 d_p)");
  EXPECT_ERROR(gas + "  drag_law: stokes\n",
               "case.yaml: gas.drag_law: must be hoelzer_sommerfeld, di_felice or ergun_wen_yu, got 'stokes'");
  EXPECT_ERROR(gas + "  start: later\n",
               "case.yaml: gas.start: must be after_settling (the seed's protocol: pour, settle, then gas) or "
               "immediately, got 'later'");
  EXPECT_ERROR(gas + "  probe_height: 0.3\n",
               "case.yaml: gas.probe_height: must lie inside the domain (at most domain.height = 0.2 m), got 0.3");
  EXPECT_ERROR(kMinimal + "gas:\n  cells: [4, 1, 40]\n  superficial_velocity: -1\n",
               "case.yaml: gas.superficial_velocity: must be >= 0, got -1");
  EXPECT_ERROR(with("  height: 0.2\n", "  height: 0.2\n  lid: true\n", gas),
               "case.yaml: domain.lid: must be false with a gas section: the gas leaves through the open top");
  EXPECT_ERROR(gas + "  viscosty: 1e-5\n", "case.yaml: gas.viscosty: unknown key (did you mean 'viscosity'?)");
}

TEST(CaseFile, GasSweepIsReadAndChecked) {
  const std::string gas = kMinimal + "gas:\n  cells: [4, 1, 40]\n";
  const CaseConfig c = parse_case(gas + "  sweep:\n    velocities: [0.1, 0.3]\n    hold_time: 0.2\n", "x");
  EXPECT_EQ(c.gas.sweep_velocities, (std::vector<double>{0.1, 0.3}));
  EXPECT_EQ(c.gas.sweep_hold_times, (std::vector<double>{0.2, 0.2}));
  EXPECT_EQ(c.gas.superficial_velocity, 0.1);
  const CaseConfig d = parse_case(gas + "  sweep:\n    velocities: [0.1, 0.3]\n    hold_time: [0.1, 0.5]\n", "x");
  EXPECT_EQ(d.gas.sweep_hold_times, (std::vector<double>{0.1, 0.5}));
  EXPECT_ERROR(gas + "  sweep:\n    velocities: [0.1, 0.3]\n    hold_time: [0.1]\n",
               "case.yaml: gas.sweep.hold_time: lists 1 times for 2 velocities");
  EXPECT_ERROR(gas + "  sweep:\n    velocities: []\n    hold_time: 0.1\n",
               "case.yaml: gas.sweep.velocities: expected a list of at least 1 numbers, got a list of 0 items");
  EXPECT_ERROR(gas + "  sweep:\n    velocities: [0.1, -0.3]\n    hold_time: 0.1\n",
               "case.yaml: gas.sweep.velocities[1]: must be >= 0, got -0.3");
  EXPECT_ERROR(gas + "  sweep:\n    velocities: [0.1]\n", "case.yaml: gas.sweep.hold_time: required key missing (gas time "
                                                           "each velocity is held [s], one for all or a list)");
  EXPECT_ERROR(gas + "  superficial_velocity: 0.2\n  sweep:\n    velocities: [0.1]\n    hold_time: 0.1\n",
               "case.yaml: gas.superficial_velocity: give either superficial_velocity or a sweep (whose first "
               "velocity it is), not both");
  EXPECT_ERROR(gas + "  sweep:\n    velocity: [0.1]\n    hold_time: 0.1\n",
               "case.yaml: gas.sweep.velocity: unknown key (did you mean 'velocities'?)");
}

TEST(CaseFile, GasHoldIsReadAndChecked) {
  const std::string gas = kMinimal + "gas:\n  cells: [4, 1, 40]\n  superficial_velocity: 0.5\n";
  const CaseConfig c = parse_case(gas + "  hold:\n    steady_window: 0.05\n", "x");
  EXPECT_EQ(c.gas.hold_steady_window, 0.05);
  EXPECT_EQ(c.gas.hold_min_time, 0.1);  // two windows at least
  EXPECT_EQ(parse_case(gas + "  hold:\n    steady_window: 0.05\n    min_time: 0.5\n", "x").gas.hold_min_time, 0.5);
  EXPECT_EQ(parse_case(gas, "x").gas.hold_steady_window, 0);
  EXPECT_ERROR(gas + "  hold:\n    min_time: 0.5\n",
               "case.yaml: gas.hold.steady_window: required key missing ([s]: the pseudo-steady test's window)");
  EXPECT_ERROR(gas + "  hold:\n    steady_window: 0\n", "case.yaml: gas.hold.steady_window: must be positive, got 0");
  EXPECT_ERROR(gas + "  hold:\n    steady_window: 0.05\n    window: 1\n",
               "case.yaml: gas.hold.window: unknown key (known keys: steady_window, min_time)");
  // With a sweep: each level held until steady, at least min_time and at most its hold_time.
  const std::string sweep = kMinimal + "gas:\n  cells: [4, 1, 40]\n  sweep:\n    velocities: [0.1, 0.2]\n";
  EXPECT_EQ(parse_case(sweep + "    hold_time: 0.1\n  hold:\n    steady_window: 0.05\n", "x").gas.hold_steady_window,
            0.05);
  EXPECT_ERROR(sweep + "    hold_time: [0.1, 0.08]\n  hold:\n    steady_window: 0.05\n",
               "case.yaml: gas.hold.min_time: each sweep level is held at least min_time (0.1 s, at least 2 x "
               "steady_window) and at most its gas.sweep.hold_time, here 0.08 s");
}

TEST(CaseFile, GasTurbulenceKeysAreReadAndChecked) {
  const std::string gas = kMinimal + "gas:\n  cells: [4, 1, 40]\n  superficial_velocity: 0.5\n";
  EXPECT_EQ(parse_case(gas, "x").gas.turbulence, fluidize::GasTurbulence::laminar);
  const CaseConfig c = parse_case(
      gas + "  turbulence: k_epsilon\n  inlet_turbulence_intensity: 0.1\n  inlet_length_scale: 0.002\n", "x");
  EXPECT_EQ(c.gas.turbulence, fluidize::GasTurbulence::k_epsilon);
  EXPECT_EQ(c.gas.inlet_turbulence_intensity, 0.1);
  EXPECT_EQ(c.gas.inlet_length_scale, 0.002);
  EXPECT_ERROR(gas + "  turbulence: les\n",
               "case.yaml: gas.turbulence: must be laminar (the gas viscosity) or k_epsilon (the seed's effective "
               "viscosity), got 'les'");
  EXPECT_ERROR(gas + "  turbulence: k_epsilon\n  inlet_turbulence_intensity: 0\n",
               "case.yaml: gas.inlet_turbulence_intensity: must be > 0 and <= 1, got 0");
  EXPECT_ERROR(gas + "  turbulence: k_epsilon\n  inlet_length_scale: -1\n",
               "case.yaml: gas.inlet_length_scale: must be positive, got -1");
  EXPECT_ERROR(gas + "  inlet_turbulence_intensity: 0.1\n",
               "case.yaml: gas.inlet_turbulence_intensity: only applies with gas.turbulence: k_epsilon (the case is "
               "laminar)");
}

// Every prefix of a full file either parses or is a CaseFileError: no crash, no other exception.
// The reader derives what the keys imply, so the solver's set-up checks nothing: the shapes, the
// insertion region, the time step from the Rayleigh and Hertz bounds at the fall's impact speed,
// the van der Waals cut-off and the gas step.
TEST(CaseFile, TheReaderDerivesTimeStepCutoffAndGasStep) {
  const std::string gas = kMinimal + "material:\n  hamaker_constant: 2.1e-21\ngas:\n  cells: [4, 1, 40]\n";
  const CaseConfig c = parse_case(gas, "x");
  const fluidize::DerivedConfig& d = c.derived;
  ASSERT_EQ(d.shapes.size(), 1u);
  EXPECT_DOUBLE_EQ(d.shapes[0].equivalent_diameter, 1e-3);
  EXPECT_DOUBLE_EQ(d.shapes[0].aspect_ratio, 2);
  // region_bottom 0 is raised to a bounding radius above the floor; the automatic top holds the
  // particles at a solid fraction of 0.2 over the 20 x 6 mm footprint.
  EXPECT_DOUBLE_EQ(d.insertion_bottom, d.shapes[0].bounding_radius);
  EXPECT_NEAR(d.insertion_top - d.insertion_bottom, 100 * d.shapes[0].volume / (0.2 * 0.02 * 0.006), 1e-12);
  EXPECT_NEAR(d.time_step.impact_speed, std::sqrt(2 * 9.81 * d.insertion_top), 1e-12);
  EXPECT_EQ(d.time_step.critical_time, std::min(d.time_step.rayleigh_time, d.time_step.hertz_time / 5));
  EXPECT_DOUBLE_EQ(d.dt, 0.2 * d.time_step.critical_time);
  EXPECT_DOUBLE_EQ(d.fall_speed, d.time_step.impact_speed);
  // A stated approach speed replaces the fall's; slow enough, the Rayleigh time governs and
  // contacts are resolved up to the speed at which the Hertz time / 5 reaches it.
  const CaseConfig slow = parse_case(with("end_time: 0.5", "end_time: 0.5\n  approach_speed: 0.01", gas), "x");
  EXPECT_DOUBLE_EQ(slow.derived.time_step.impact_speed, 0.01);
  EXPECT_TRUE(slow.derived.time_step.rayleigh_governs());
  EXPECT_DOUBLE_EQ(slow.derived.dt, 0.2 * slow.derived.time_step.rayleigh_time);
  EXPECT_GT(slow.derived.dt, d.dt);
  // From the gas: the Stokes speed of the particle (1 mm: 41 m/s, so the fall governs) ...
  const CaseConfig coarse = parse_case(with("end_time: 0.5", "end_time: 0.5\n  approach_speed: gas", gas), "x");
  EXPECT_DOUBLE_EQ(coarse.derived.time_step.impact_speed, d.fall_speed);
  // ... and at 50 um (1349.5 kg/m^3 in air) 0.102 m/s, plus twice the superficial velocity.
  const std::string fine_case = with("diameter: 1.0e-3", "diameter: 5.0e-5",
                                with("cells: [4, 1, 40]", "cells: [4, 1, 40]\n  superficial_velocity: 0.02", gas));
  const CaseConfig fine_gas = parse_case(with("end_time: 0.5", "end_time: 0.5\n  approach_speed: gas", fine_case), "x");
  const double stokes = (1349.5 - 1.205) * 9.81 * 25e-10 / (18 * 1.8e-5);
  EXPECT_NEAR(stokes, 0.102, 0.001);
  EXPECT_DOUBLE_EQ(fine_gas.derived.gas_approach_speed, stokes + 2 * 0.02);
  EXPECT_DOUBLE_EQ(fine_gas.derived.time_step.impact_speed, std::min(fine_gas.derived.fall_speed, stokes + 0.04));
  // For 1 mm particles the force is below 1 % of the weight from 2 h_min on: h_max = 2 h_min.
  EXPECT_DOUBLE_EQ(d.h_max, 2e-9);
  EXPECT_DOUBLE_EQ(d.gas_dt, 50 * d.dt);
  EXPECT_DOUBLE_EQ(d.probe_height, 0.9 * 0.2);
  // For 50 um ones, where the sphere-sphere force of the particle's size falls to 1 % of its weight.
  const CaseConfig fine = parse_case(with("    diameter: 1.0e-3\n", "    diameter: 50.0e-6\n", gas), "x");
  const double weight = fine.derived.shapes[0].mass * 9.81;
  EXPECT_DOUBLE_EQ(fine.derived.h_max, fluidize::default_vdw_cutoff(2.1e-21, 25e-6, weight, 0.01, 1e-9));
  EXPECT_GT(fine.derived.h_max, 1e-8);
  const CaseConfig dry = parse_case(with("  end_time: 0.5\n", "  end_time: 0.5\n  dt: 1e-7\n"), "x");
  EXPECT_EQ(dry.derived.dt, 1e-7);
  EXPECT_EQ(dry.derived.h_max, 0);  // no cohesion
  EXPECT_EQ(dry.derived.gas_dt, 0);
}

TEST(CaseFile, DerivedQuantitiesAreCheckedNamingTheirKey) {
  EXPECT_ERROR_HAS(with("  end_time: 0.5\n", "  end_time: 0.5\n  dt: 1e-4\n"),
                   "case.yaml: time.dt: 0.0001 s is above the safe bound");
  EXPECT_ERROR_HAS(kMinimal + "gas:\n  cells: [4, 1, 40]\n  superficial_velocity: 0.5\n  dem_steps_per_gas_step: 20000\n",
                   "case.yaml: gas.dem_steps_per_gas_step: the gas step 20000 x dt");
  EXPECT_ERROR_HAS(kMinimal + "gas:\n  cells: [4, 1, 40]\n  sweep:\n    velocities: [0.1]\n    hold_time: 1e-6\n",
                   "case.yaml: gas.sweep.hold_time: 1e-06 s is shorter than two gas steps");
  EXPECT_ERROR_HAS(kMinimal + "material:\n  hamaker_constant: 1e-10\n",
                   "case.yaml: cohesion.cutoff_weight_fraction: derives h_max = ");
  EXPECT_ERROR_HAS(with("  height: 0.2\n", "  height: 0.0035\n") + "insertion:\n  region_bottom: 0.0029\n",
                   "case.yaml: domain.height: the region for particle centres is empty (z from 0.0029 to "
                   "0.0027063 m); increase domain.height or lower insertion.region_bottom");
}

// A misspelt required key is reported as misspelt, not as the key it was meant to be, missing;
// at the top level too, where the missing key's section is read before the top's keys are checked.
TEST(CaseFile, MisspeltRequiredKeysAreReportedAsUnknown) {
  EXPECT_ERROR(with("  end_time: 0.5\n", "  endtime: 0.5\n"),
               "case.yaml: time.endtime: unknown key (did you mean 'end_time'?)");
  EXPECT_ERROR(with("domain:\n", "domian:\n"), "case.yaml: domian: unknown key (did you mean 'domain'?)");
  EXPECT_ERROR(with("  - count: 100\n", "  - cont: 100\n"),
               "case.yaml: particles[0].cont: unknown key (did you mean 'count'?)");
}

TEST(CaseFile, TruncatedFilesNeverCrash) {
  const std::string text =
      kMinimal + "material:\n  friction: 0.3\ngravity: [0, 0, -9.81]\nsettle:\n  enabled: true\n";
  int parsed = 0;
  int rejected = 0;
  for (std::size_t n = 0; n <= text.size(); ++n) {
    try {
      parse_case(text.substr(0, n), "cut.yaml");
      ++parsed;
    } catch (const CaseFileError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("cut.yaml: ", 0), 0u) << e.what();
      ++rejected;
    } catch (...) {
      ADD_FAILURE() << "not a CaseFileError at prefix length " << n;
    }
  }
  EXPECT_GT(parsed, 0);
  EXPECT_GT(rejected, 0);
}

// Random edits of a full file: each result parses or is a CaseFileError naming the source.
TEST(CaseFile, MangledFilesNeverCrash) {
  const char* root = std::getenv("FLUIDIZE_SOURCE_DIR");
  ASSERT_NE(root, nullptr);
  std::ifstream in(std::filesystem::path(root) / "examples" / "quick-packing.yaml");
  const std::string base{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  ASSERT_FALSE(base.empty());
  const std::string alphabet = " \t\n:-[]{},'\"#&*!|>%@`0123456789.eE+axyz?~";
  std::mt19937 rng(12345);
  int rejected = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    std::string text = base;
    for (int edit = 0; edit < 3; ++edit) {
      const std::size_t at = rng() % text.size();
      const char c = alphabet[rng() % alphabet.size()];
      switch (rng() % 3) {
        case 0:
          text[at] = c;
          break;
        case 1:
          text.insert(at, 1, c);
          break;
        default:
          text.erase(at, 1);
          break;
      }
    }
    try {
      parse_case(text, "mangled.yaml");
    } catch (const CaseFileError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("mangled.yaml: ", 0), 0u) << e.what();
      ++rejected;
    } catch (...) {
      ADD_FAILURE() << "not a CaseFileError for:\n" << text;
    }
  }
  EXPECT_GT(rejected, 50);
}

TEST(CaseFile, MissingFileIsAClearError) {
  const std::string missing = "/nonexistent-dir/no-such-case.yaml";
  try {
    fluidize::load_case_file(missing);
    ADD_FAILURE() << "no error for a missing file";
  } catch (const CaseFileError& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": cannot read the case file: no such file");
  }
  try {
    fluidize::load_case_file(std::filesystem::temp_directory_path().string());
    ADD_FAILURE() << "no error for a directory";
  } catch (const CaseFileError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot read the case file: it is a directory"), std::string::npos);
  }
}

TEST(CaseFile, LoadKeepsTextAndNamesTheCaseAfterTheFile) {
  // One name per process: the serial and OpenMP binaries may run at the same time.
  const auto path =
      std::filesystem::temp_directory_path() / ("fluidize-case-" + std::to_string(::getpid()) + ".yaml");
  {
    std::ofstream out(path, std::ios::binary);
    out << kMinimal;
  }
  const CaseConfig c = fluidize::load_case_file(path.string());
  std::filesystem::remove(path);
  EXPECT_EQ(c.source_text, kMinimal);
  EXPECT_EQ(c.name, path.stem().string());
  EXPECT_EQ(c.particles[0].count, 100);
}

std::filesystem::path examples_dir() {
  const char* root = std::getenv("FLUIDIZE_SOURCE_DIR");
  return std::filesystem::path(root ? root : ".") / "examples";
}

TEST(CaseFile, AllExamplesLoad) {
  ASSERT_NE(std::getenv("FLUIDIZE_SOURCE_DIR"), nullptr) << "CTest sets FLUIDIZE_SOURCE_DIR";
  int loaded = 0;
  for (const auto& entry : std::filesystem::directory_iterator(examples_dir())) {
    if (entry.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(fluidize::load_case_file(entry.path().string())) << entry.path();
    ++loaded;
  }
  EXPECT_GE(loaded, 10);
}

TEST(CaseFile, SeedExamplesAreTheSeedsPackings) {
  const double d_p = 1e-3;
  for (const char* alpha : {"0.25", "0.5", "0.75", "1.0", "1.5", "2.0", "2.5", "3.0", "3.5"}) {
    const auto path = examples_dir() / (std::string("seed-packing-alpha-") + alpha + ".yaml");
    SCOPED_TRACE(path.string());
    const CaseConfig c = fluidize::load_case_file(path.string());
    ASSERT_EQ(c.particles.size(), 1u);
    EXPECT_EQ(c.particles[0].count, 18000);
    EXPECT_EQ(c.particles[0].aspect_ratio, std::stod(alpha));
    EXPECT_EQ(c.particles[0].diameter, d_p);
    EXPECT_EQ(c.particles[0].density, 1349.5);
    EXPECT_NEAR(c.domain.width, 60 * d_p, 1e-12);
    EXPECT_NEAR(c.domain.thickness, 6 * d_p, 1e-12);
    EXPECT_NEAR(c.domain.height, 480 * d_p, 1e-12);
    EXPECT_TRUE(c.domain.periodic_y);
    EXPECT_EQ(c.material.youngs_modulus, 1e7);
    EXPECT_EQ(c.material.poisson_ratio, 0.3);
    EXPECT_EQ(c.material.friction, 0.3);
    EXPECT_EQ(c.material.normal_damping, 0.3);
    // The seed gives no mu_r; the examples use 0.01 d_p (docs/dem-model.md).
    EXPECT_NEAR(c.material.rolling_friction, 0.01 * d_p, 1e-15);
    EXPECT_EQ(c.material.hamaker_constant, 0.0);
    EXPECT_TRUE(c.settle.enabled);
  }
  const CaseConfig quick = fluidize::load_case_file((examples_dir() / "quick-packing.yaml").string());
  EXPECT_EQ(quick.particles[0].count, 2000);
  EXPECT_EQ(quick.particles[0].aspect_ratio, 2.0);
  EXPECT_NEAR(quick.domain.width, 20 * d_p, 1e-12);
  EXPECT_NEAR(quick.domain.thickness, 6 * d_p, 1e-12);
  EXPECT_NEAR(quick.domain.height, 200 * d_p, 1e-12);
  EXPECT_LE(quick.time.end_time, 1.0);
  EXPECT_TRUE(quick.settle.enabled);
}

// The complete example in docs/case-file.md is a valid case, and the same as the file it quotes.
TEST(CaseFile, DocumentedExampleLoads) {
  std::ifstream in(examples_dir().parent_path() / "docs" / "case-file.md");
  const std::string doc{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const auto section = doc.find("## A complete example");
  ASSERT_NE(section, std::string::npos);
  const auto begin = doc.find("```yaml\n", section);
  ASSERT_NE(begin, std::string::npos);
  const auto end = doc.find("```", begin + 8);
  ASSERT_NE(end, std::string::npos);
  const CaseConfig documented = parse_case(doc.substr(begin + 8, end - begin - 8), "case-file.md");
  const CaseConfig file = fluidize::load_case_file((examples_dir() / "seed-packing-alpha-2.0.yaml").string());
  EXPECT_EQ(documented.name, file.name);
  EXPECT_EQ(documented.particles[0].count, file.particles[0].count);
  EXPECT_EQ(documented.particles[0].aspect_ratio, file.particles[0].aspect_ratio);
  EXPECT_EQ(documented.domain.height, file.domain.height);
  EXPECT_EQ(documented.insertion.region_top, file.insertion.region_top);
  EXPECT_EQ(documented.settle.min_time, file.settle.min_time);
  EXPECT_EQ(documented.time.end_time, file.time.end_time);
  EXPECT_EQ(documented.output.checkpoint_interval, file.output.checkpoint_interval);
}

}  // namespace
