// Case files: YAML -> CaseConfig, with every check on user input in this one file.
// Errors stop at the first problem and read "<source>: <key path>: <reason>".
#include "io/case_file.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/shape.hpp"
#include "core/time_step.hpp"
#include "kernels/laws/van_der_waals.hpp"
#include "kernels/setup/particle_insertion.hpp"

namespace fluidize {
namespace {

constexpr long long kMaxTotalParticles = 50000000;
constexpr double kMinAspectRatio = 0.1;
constexpr double kMaxAspectRatio = 10;
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string format_number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// ---------------------------------------------------------------- allowed ranges

struct Range {
  double lo = -kInf;
  double hi = kInf;
  bool lo_open = false;
  bool hi_open = false;

  bool contains(double v) const {
    const bool above = lo_open ? v > lo : v >= lo;
    const bool below = hi_open ? v < hi : v <= hi;
    return above && below;
  }

  std::string describe() const {
    const std::string lo_op = lo_open ? "> " : ">= ";
    const std::string hi_op = hi_open ? "< " : "<= ";
    const bool has_lo = lo > -kInf;
    const bool has_hi = hi < kInf;
    if (has_lo && has_hi) {
      if (!lo_open && !hi_open) return "must be between " + format_number(lo) + " and " + format_number(hi);
      return "must be " + lo_op + format_number(lo) + " and " + hi_op + format_number(hi);
    }
    if (has_lo) return lo == 0 && lo_open ? "must be positive" : "must be " + lo_op + format_number(lo);
    if (has_hi) return "must be " + hi_op + format_number(hi);
    return "may be any number";
  }
};

Range any_number() { return {}; }
Range positive() { return {0, kInf, true, false}; }
Range non_negative() { return {0, kInf, false, false}; }
Range between(double lo, double hi) { return {lo, hi, false, false}; }
Range strictly_between(double lo, double hi) { return {lo, hi, true, true}; }
Range above_up_to(double lo, double hi) { return {lo, hi, true, false}; }

// ---------------------------------------------------------------- "did you mean"

std::string squashed(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c != '_' && c != '-' && c != ' ')
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

// Edit distance where swapping two neighbours costs one edit (optimal string alignment).
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[a.size()][b.size()];
}

// The known key a misspelt one most likely meant, or "" when none is close. Case,
// underscores and dashes are ignored too, so youngsModulus finds youngs_modulus.
std::string closest_key(const std::string& key, const std::vector<std::string>& known) {
  std::string best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (const auto& k : known) {
    const std::size_t dist = std::min(edit_distance(key, k), edit_distance(squashed(key), squashed(k)));
    const std::size_t tolerance = std::max<std::size_t>(1, k.size() / 3);
    if (dist <= tolerance && dist < best_distance) {
      best = k;
      best_distance = dist;
    }
  }
  return best;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// ---------------------------------------------------------------- one value

bool is_quoted(const YAML::Node& n) { return n.Tag() == "!" || n.Tag() == "tag:yaml.org,2002:str"; }

std::string describe_node(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null:
      return "nothing (an empty value)";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Scalar:
      return (is_quoted(n) ? "the quoted text '" : "'") + n.Scalar() + "'";
    default:
      return "an undefined value";
  }
}

bool is_yaml_non_finite(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s == ".inf" || s == "+.inf" || s == "-.inf" || s == ".nan";
}

// One YAML value with the key path that names it in messages. A required key that is absent
// reads as an absent Field: its reads give zeros and never fail, since the missing key is
// reported once every key of the file has been checked (ReadContext).
class Field {
 public:
  Field(const std::string& source, std::string path, YAML::Node node, bool absent = false)
      : source_(&source), path_(std::move(path)), node_(std::move(node)), absent_(absent) {}

  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }
  bool absent() const { return absent_; }

  [[noreturn]] void fail(const std::string& reason) const {
    throw CaseFileError(*source_ + ": " + path_ + ": " + reason);
  }

  double number(const Range& range) const {
    if (absent_) return 0;
    const std::string& s = plain_scalar("a number");
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end == s.c_str() || *end != '\0') {
      if (is_yaml_non_finite(s)) fail("must be a finite number, got " + s);
      fail("expected a number, got '" + s + "'");
    }
    if (!std::isfinite(v)) fail("must be a finite number, got " + s);
    if (!range.contains(v)) fail(range.describe() + ", got " + s);
    return v;
  }

  long long integer(long long lo, long long hi) const {
    if (absent_) return lo;
    const std::string& s = plain_scalar("an integer");
    char* end = nullptr;
    // Out of range, strtoll saturates at LLONG_MIN/MAX, which the bounds below then reject.
    const long long v = std::strtoll(s.c_str(), &end, 10);
    if (end == s.c_str() || *end != '\0') not_an_integer(s);
    if (v >= lo && v <= hi) return v;
    if (hi != std::numeric_limits<int>::max()) {
      fail("must be between " + std::to_string(lo) + " and " + std::to_string(hi) + ", got " + s);
    }
    fail(std::string(v < lo ? "must be at least " + std::to_string(lo)
                            : "must be at most " + std::to_string(hi)) +
         ", got " + s);
  }

  std::uint64_t unsigned_integer() const {
    const std::string& s = plain_scalar("an integer");
    if (!s.empty() && s[0] == '-') fail("must be a non-negative integer, got " + s);
    errno = 0;
    char* end = nullptr;
    const unsigned long long v = std::strtoull(s.c_str(), &end, 10);
    if (end == s.c_str() || *end != '\0') not_an_integer(s);
    if (errno == ERANGE) {
      fail("must be at most " + std::to_string(std::numeric_limits<std::uint64_t>::max()) + ", got " + s);
    }
    return static_cast<std::uint64_t>(v);
  }

  bool flag() const {
    const std::string& s = plain_scalar("true or false");
    for (const char* t : {"true", "True", "TRUE", "yes", "Yes", "YES", "on", "On", "ON"}) {
      if (s == t) return true;
    }
    for (const char* f : {"false", "False", "FALSE", "no", "No", "NO", "off", "Off", "OFF"}) {
      if (s == f) return false;
    }
    fail("expected true or false, got '" + s + "'");
  }

  std::string text() const {
    if (!node_.IsScalar()) fail("expected a text, got " + describe_node(node_));
    return node_.Scalar();
  }

  std::vector<double> numbers(const Range& each, std::size_t at_least) const {
    if (absent_) return std::vector<double>(at_least, 0.0);
    if (!node_.IsSequence() || node_.size() < at_least)
      fail("expected a list of at least " + std::to_string(at_least) + " numbers, got " +
           (node_.IsSequence() ? "a list of " + std::to_string(node_.size()) + " items" : describe_node(node_)));
    std::vector<double> v;
    for (std::size_t k = 0; k < node_.size(); ++k)
      v.push_back(Field(*source_, path_ + "[" + std::to_string(k) + "]", node_[k]).number(each));
    return v;
  }

  Vec3 vec3(const Range& each) const {
    if (absent_) return {};
    if (!node_.IsSequence() || node_.size() != 3) {
      const std::string got =
          node_.IsSequence() ? "a list of " + std::to_string(node_.size()) + " items" : describe_node(node_);
      fail("expected a list of 3 numbers [x, y, z], got " + got);
    }
    Vec3 v;
    for (int k = 0; k < 3; ++k) {
      v[k] = Field(*source_, path_ + "[" + std::to_string(k) + "]", node_[k]).number(each);
    }
    return v;
  }

 private:
  // The scalar text of a value that must be a plain (unquoted) number or flag.
  const std::string& plain_scalar(const std::string& expected) const {
    if (!node_.IsScalar()) fail("expected " + expected + ", got " + describe_node(node_));
    if (is_quoted(node_))
      fail("expected " + expected + ", got " + describe_node(node_) + " (remove the quotes)");
    return node_.Scalar();
  }

  [[noreturn]] void not_an_integer(const std::string& s) const {
    char* end = nullptr;
    const double as_double = std::strtod(s.c_str(), &end);
    if (end != s.c_str() && *end == '\0' && std::isfinite(as_double)) fail("must be an integer, got " + s);
    fail("expected an integer, got '" + s + "'");
  }

  const std::string* source_;
  std::string path_;
  YAML::Node node_;
  bool absent_ = false;
};

// ---------------------------------------------------------------- one map of keys

// One file's reading: its name for messages, and the first required key found missing. That one
// is reported after every section's keys have been checked, so that a misspelt key is reported as
// misspelt rather than as the key it was meant to be, missing.
struct ReadContext {
  std::string source;
  std::string first_missing;  // "<source>: <path>: required key missing (...)", or empty
};

template <class E>
struct Choice {
  const char* word;
  E value;
  const char* meaning = nullptr;  // shown in the error message: "a (meaning), b or c"
};

// A YAML map of keys. The keys it knows are the ones its reader reads: each read names its key,
// and check_keys(), after the reads, reports any other key as unknown (with the closest known one).
class Section {
 public:
  Section(ReadContext& context, std::string path, const YAML::Node& node)
      : context_(&context), path_(std::move(path)) {
    if (!node.IsDefined() || node.IsNull()) return;  // absent or empty: all defaults
    if (!node.IsMap()) fail_here("expected a map of keys, got " + describe_node(node));
    for (const auto& entry : node) {
      // Copies: the nodes are handles, and the iterator's pair is a temporary.
      const YAML::Node key_node = entry.first;
      if (!key_node.IsScalar()) fail_here("a key must be a plain name, got " + describe_node(key_node));
      const std::string key = key_node.Scalar();
      for (const auto& seen : entries_) {
        if (seen.first == key) {
          throw CaseFileError(source() + ": " + path_of(key) + ": duplicate key (first given on line " +
                              std::to_string(seen.second.first.Mark().line + 1) + ")");
        }
      }
      entries_.emplace_back(key, std::make_pair(key_node, YAML::Node(entry.second)));
    }
  }

  const std::string& source() const { return context_->source; }
  ReadContext& context() const { return *context_; }
  std::string path_of(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  std::optional<Field> get(const std::string& key) const {
    if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.push_back(key);
    for (const auto& e : entries_) {
      if (e.first == key) return Field(source(), path_of(key), e.second.second);
    }
    return std::nullopt;
  }

  bool has(const std::string& key) const { return get(key).has_value(); }

  // An absent required key is recorded and reads as an absent Field (see ReadContext).
  Field require(const std::string& key, const std::string& hint = "") const {
    if (auto f = get(key)) return *f;
    if (context_->first_missing.empty())
      context_->first_missing =
          source() + ": " + path_of(key) + ": required key missing" + (hint.empty() ? "" : " (" + hint + ")");
    return Field(source(), path_of(key), YAML::Node(), true);
  }

  Section child(const std::string& key) const {
    auto f = get(key);
    return Section(*context_, path_of(key), f ? f->node() : YAML::Node());
  }

  // Every key given must be one the reader read.
  void check_keys() const {
    for (const auto& e : entries_) {
      if (std::find(known_.begin(), known_.end(), e.first) != known_.end()) continue;
      const std::string guess = closest_key(e.first, known_);
      const std::string hint = guess.empty() ? "known keys: " + joined(known_) : "did you mean '" + guess + "'?";
      throw CaseFileError(source() + ": " + path_of(e.first) + ": unknown key (" + hint + ")");
    }
  }

  [[noreturn]] void fail(const std::string& key, const std::string& reason) const {
    throw CaseFileError(source() + ": " + path_of(key) + ": " + reason);
  }

  // Each read leaves `out` (holding the default) alone when the key is absent.
  bool read(const std::string& key, double& out, const Range& range) const {
    auto f = get(key);
    if (f) out = f->number(range);
    return f.has_value();
  }
  bool read(const std::string& key, int& out, long long lo, long long hi) const {
    auto f = get(key);
    if (f) out = static_cast<int>(f->integer(lo, hi));
    return f.has_value();
  }
  bool read(const std::string& key, bool& out) const {
    auto f = get(key);
    if (f) out = f->flag();
    return f.has_value();
  }
  // A word from a fixed list ("must be a (meaning), b or c, got 'x'").
  template <class E, std::size_t N>
  bool read_choice(const std::string& key, E& out, const Choice<E> (&choices)[N]) const {
    auto f = get(key);
    if (!f) return false;
    const std::string word = f->text();
    std::string listed;
    for (std::size_t k = 0; k < N; ++k) {
      if (word == choices[k].word) {
        out = choices[k].value;
        return true;
      }
      listed += (k == 0 ? "" : (k + 1 == N ? " or " : ", ")) + std::string(choices[k].word) +
                (choices[k].meaning ? std::string(" (") + choices[k].meaning + ")" : "");
    }
    fail(key, "must be " + listed + ", got '" + word + "'");
  }

 private:
  [[noreturn]] void fail_here(const std::string& reason) const {
    throw CaseFileError(source() + ": " + (path_.empty() ? "(top level)" : path_) + ": " + reason);
  }

  ReadContext* context_;
  std::string path_;
  mutable std::vector<std::string> known_;
  std::vector<std::pair<std::string, std::pair<YAML::Node, YAML::Node>>> entries_;
};

// The words of each choice, for reading and for naming a choice in outputs.
const Choice<ContactNormal> contact_normals[] = {{"minimum_translation", ContactNormal::minimum_translation},
                                                 {"geometric_potential", ContactNormal::geometric_potential}};
const Choice<DragLaw> drag_laws[] = {{"hoelzer_sommerfeld", DragLaw::hoelzer_sommerfeld},
                                     {"di_felice", DragLaw::di_felice},
                                     {"ergun_wen_yu", DragLaw::ergun_wen_yu}};
const Choice<GasStart> gas_starts[] = {
    {"after_settling", GasStart::after_settling, "the seed's protocol: pour, settle, then gas"},
    {"immediately", GasStart::immediately}};
const Choice<GasTurbulence> gas_turbulences[] = {
    {"laminar", GasTurbulence::laminar, "the gas viscosity"},
    {"k_epsilon", GasTurbulence::k_epsilon, "the seed's effective viscosity"}};

template <class E, std::size_t N>
std::string word_of(E value, const Choice<E> (&choices)[N]) {
  for (const Choice<E>& c : choices)
    if (c.value == value) return c.word;
  return "?";
}

// ---------------------------------------------------------------- the sections
// Each reader reads its keys, then checks that no other key was given.

ParticleKindConfig read_particle_kind(const Section& s) {
  ParticleKindConfig k;
  k.count = static_cast<int>(s.require("count").integer(1, kMaxTotalParticles));
  s.read("density", k.density, positive());
  const bool has_diameter = s.read("diameter", k.diameter, positive());
  const bool has_aspect_ratio =
      s.read("aspect_ratio", k.aspect_ratio, between(kMinAspectRatio, kMaxAspectRatio));
  const auto axes = s.get("semi_axes");
  s.check_keys();
  if (axes) {
    if (has_diameter || has_aspect_ratio) {
      s.fail("semi_axes", "give either semi_axes or diameter (with aspect_ratio), not both");
    }
    const Vec3 a = axes->vec3(positive());
    const double largest = std::max({a.x, a.y, a.z});
    const double smallest = std::min({a.x, a.y, a.z});
    if (largest > kMaxAspectRatio * smallest) {
      axes->fail("the largest semi-axis may be at most " + format_number(kMaxAspectRatio) +
                 " times the smallest, got " + format_number(largest / smallest));
    }
    const Shape shape = make_ellipsoid(a.x, a.y, a.z, k.density);
    k.semi_axes = a;
    k.diameter = shape.equivalent_diameter;
    k.aspect_ratio = shape.aspect_ratio;
  } else if (!has_diameter) {
    s.fail("diameter", "required key missing (give diameter, with an optional aspect_ratio, or semi_axes)");
  }
  return k;
}

std::vector<ParticleKindConfig> read_particles(const Section& top) {
  const Field list = top.require("particles", "a list of particle kinds");
  if (list.absent()) return {};
  const YAML::Node& node = list.node();
  if (node.IsNull() || (node.IsSequence() && node.size() == 0))
    list.fail("must list at least one particle kind");
  if (!node.IsSequence()) {
    list.fail("expected a list of particle kinds (each starting with '- '), got " + describe_node(node));
  }
  std::vector<ParticleKindConfig> kinds;
  long long total = 0;
  for (std::size_t i = 0; i < node.size(); ++i) {
    kinds.push_back(read_particle_kind(Section(top.context(), list.path() + "[" + std::to_string(i) + "]", node[i])));
    total += kinds.back().count;
  }
  if (total > kMaxTotalParticles) {
    list.fail("the total count must be at most " + std::to_string(kMaxTotalParticles) + ", got " +
              std::to_string(total));
  }
  return kinds;
}

Material read_material(const Section& s) {
  Material m;
  s.read("youngs_modulus", m.youngs_modulus, positive());
  s.read("poisson_ratio", m.poisson_ratio, strictly_between(0, 0.5));
  s.read("friction", m.friction, non_negative());
  s.read("rolling_friction", m.rolling_friction, non_negative());
  s.read("normal_damping", m.normal_damping, between(0, 1));
  s.read("tangential_damping", m.tangential_damping, between(0, 1));
  s.read("hamaker_constant", m.hamaker_constant, non_negative());
  s.check_keys();
  return m;
}

DomainConfig read_domain(const Section& top) {
  top.require("domain", "needs width, thickness and height");
  const Section s = top.child("domain");
  DomainConfig d;
  d.width = s.require("width").number(positive());
  d.thickness = s.require("thickness").number(positive());
  d.height = s.require("height").number(positive());
  s.read("periodic_y", d.periodic_y);
  s.read("lid", d.lid);
  s.check_keys();
  return d;
}

InsertionConfig read_insertion(const Section& s) {
  InsertionConfig c;
  s.read("region_bottom", c.region_bottom, non_negative());
  s.read("region_top", c.region_top, non_negative());
  s.read("initial_speed", c.initial_speed, non_negative());
  s.read("max_attempts_per_particle", c.max_attempts_per_particle, 1, std::numeric_limits<int>::max());
  s.check_keys();
  return c;
}

SettleConfig read_settle(const Section& s) {
  SettleConfig c;
  s.read("enabled", c.enabled);
  s.read("max_kinetic_energy_per_weight", c.max_kinetic_energy_per_weight, positive());
  s.read("max_velocity", c.max_velocity, non_negative());
  s.read("min_time", c.min_time, non_negative());
  s.read("check_interval", c.check_interval, non_negative());
  s.check_keys();
  return c;
}

TimeConfig read_time(const Section& top) {
  top.require("time", "needs end_time");
  const Section s = top.child("time");
  TimeConfig t;
  if (auto dt = s.get("dt")) t.dt = dt->number(positive());
  s.read("safety_factor", t.safety_factor, above_up_to(0, 1));
  if (auto v = s.get("approach_speed")) {
    const std::string word = v->node().IsScalar() ? v->node().Scalar() : "";
    char* end = nullptr;
    const bool numeric = !word.empty() && (std::strtod(word.c_str(), &end), *end == '\0');
    if (word == "gas")
      t.approach_speed_from_gas = true;
    else if (!numeric && !word.empty() && !is_yaml_non_finite(word))
      v->fail("expected a speed in m/s or gas, got '" + word + "'");
    else
      t.approach_speed = v->number(above_up_to(0, 1000));
  }
  t.end_time = s.require("end_time").number(positive());
  s.check_keys();
  return t;
}

OutputConfig read_output(const Section& s) {
  OutputConfig o;
  s.read("snapshot_interval", o.snapshot_interval, non_negative());
  s.read("timeseries_interval", o.timeseries_interval, non_negative());
  s.read("checkpoint_interval", o.checkpoint_interval, non_negative());
  s.read("progress_interval", o.progress_interval, non_negative());
  s.check_keys();
  return o;
}

// The van der Waals cut-offs. h_max is either given or derived from cutoff_weight_fraction (by
// derive_case, from the particle weights), never both.
CohesionConfig read_cohesion(const Section& s) {
  CohesionConfig c;
  s.read("h_min", c.h_min, positive());
  if (auto f = s.get("h_max")) c.h_max = f->number(positive());
  const bool has_fraction = s.read("cutoff_weight_fraction", c.cutoff_weight_fraction, above_up_to(0, 1));
  s.read("walls", c.walls);
  s.check_keys();
  if (c.h_max && has_fraction) {
    s.fail("cutoff_weight_fraction", "give either h_max or cutoff_weight_fraction (which derives h_max), not both");
  }
  if (c.h_max && !(*c.h_max > c.h_min)) {
    s.fail("h_max", "must be above cohesion.h_min = " + format_number(c.h_min) + " m, got " +
                        format_number(*c.h_max));
  }
  return c;
}

void read_sweep(const Section& sweep, GasConfig& g) {
  g.sweep_velocities = sweep.require("velocities", "the superficial velocities [m/s], in order").numbers(non_negative(), 1);
  const Field hold = sweep.require("hold_time", "gas time each velocity is held [s], one for all or a list");
  sweep.check_keys();
  if (hold.node().IsSequence()) {
    g.sweep_hold_times = hold.numbers(positive(), 1);
    if (g.sweep_hold_times.size() != g.sweep_velocities.size())
      sweep.fail("hold_time", "lists " + std::to_string(g.sweep_hold_times.size()) + " times for " +
                                  std::to_string(g.sweep_velocities.size()) + " velocities");
  } else {
    g.sweep_hold_times.assign(g.sweep_velocities.size(), hold.number(positive()));
  }
}

// The gas grid is given as cells: [nx, ny, nz]; each must be a whole number.
GasConfig read_gas(const Section& top) {
  GasConfig g;
  g.enabled = top.has("gas");
  const Section s = top.child("gas");
  s.read("density", g.density, positive());
  s.read("viscosity", g.viscosity, positive());
  const bool has_velocity = s.read("superficial_velocity", g.superficial_velocity, non_negative());
  if (s.has("sweep")) {
    read_sweep(s.child("sweep"), g);
    if (has_velocity)
      s.fail("superficial_velocity", "give either superficial_velocity or a sweep (whose first velocity it is), not both");
    g.superficial_velocity = g.sweep_velocities.front();
  }
  if (g.enabled) {
    const Field cells = s.require("cells", "[nx, ny, nz]: cells across width, thickness and height");
    const Vec3 n = cells.vec3(between(1, 1e6));
    const auto whole = [&](double v, const char* axis, int least) {
      if (!cells.absent() && (v != std::floor(v) || v < least))
        s.fail("cells", std::string("the ") + axis + " count must be a whole number >= " + std::to_string(least) +
                            ", got " + format_number(v));
      return static_cast<int>(v);
    };
    g.cells_x = whole(n.x, "x (width)", 2);
    g.cells_y = whole(n.y, "y (thickness)", 1);
    g.cells_z = whole(n.z, "z (height)", 2);
  }
  s.read("dem_steps_per_gas_step", g.dem_steps_per_gas_step, 1, 100000);
  if (s.has("hold")) {
    const Section h = s.child("hold");
    h.require("steady_window", "[s]: the pseudo-steady test's window");
    h.read("steady_window", g.hold_steady_window, positive());
    const bool has_min = h.read("min_time", g.hold_min_time, non_negative());
    h.check_keys();
    if (!has_min || g.hold_min_time < 2 * g.hold_steady_window) g.hold_min_time = 2 * g.hold_steady_window;
    // With a sweep each level is held until steady, at most its hold_time.
    for (double t : g.sweep_hold_times)
      if (t < g.hold_min_time)
        h.fail("min_time", "each sweep level is held at least min_time (" + format_number(g.hold_min_time) +
                               " s, at least 2 x steady_window) and at most its gas.sweep.hold_time, here " +
                               format_number(t) + " s");
  }
  s.read_choice("drag_law", g.drag_law, drag_laws);
  s.read_choice("start", g.start, gas_starts);
  s.read("probe_height", g.probe_height, non_negative());
  s.read("pressure_tolerance", g.pressure_tolerance, strictly_between(0, 1e-3));
  s.read_choice("turbulence", g.turbulence, gas_turbulences);
  const bool has_intensity = s.read("inlet_turbulence_intensity", g.inlet_turbulence_intensity, above_up_to(0, 1));
  const bool has_length = s.read("inlet_length_scale", g.inlet_length_scale, positive());
  s.check_keys();
  if ((has_intensity || has_length) && g.turbulence != GasTurbulence::k_epsilon)
    s.fail(has_intensity ? "inlet_turbulence_intensity" : "inlet_length_scale",
           "only applies with gas.turbulence: k_epsilon (the case is laminar)");
  return g;
}

CaseConfig read_case(ReadContext& context, const YAML::Node& root) {
  const Section top(context, "", root);
  CaseConfig c;
  if (auto f = top.get("name")) c.name = f->text();
  if (auto f = top.get("seed")) c.seed = f->unsigned_integer();
  c.particles = read_particles(top);
  c.material = read_material(top.child("material"));
  c.domain = read_domain(top);
  if (auto f = top.get("gravity")) c.gravity = f->vec3(any_number());
  c.insertion = read_insertion(top.child("insertion"));
  c.settle = read_settle(top.child("settle"));
  c.time = read_time(top);
  c.output = read_output(top.child("output"));
  {
    const Section s = top.child("neighbor");
    s.read("skin", c.neighbor.skin, above_up_to(0, 1));
    s.check_keys();
  }
  {
    const Section s = top.child("contact");
    s.read_choice("normal", c.contact.normal, contact_normals);
    s.check_keys();
  }
  {
    const Section s = top.child("guard");
    s.read("max_overlap_fraction", c.guard.max_overlap_fraction, above_up_to(0, 1));
    s.check_keys();
  }
  c.cohesion = read_cohesion(top.child("cohesion"));
  c.gas = read_gas(top);
  top.check_keys();
  if (!context.first_missing.empty()) throw CaseFileError(context.first_missing);
  return c;
}

// ---------------------------------------------------------------- combinations

[[noreturn]] void fail_at(const std::string& source, const std::string& path, const std::string& reason) {
  throw CaseFileError(source + ": " + path + ": " + reason);
}

// The shape of a kind: its semi-axes when given, else the spheroid of its diameter and aspect ratio.
Shape shape_of(const ParticleKindConfig& k) {
  return k.semi_axes ? make_ellipsoid(k.semi_axes->x, k.semi_axes->y, k.semi_axes->z, k.density)
                     : make_spheroid(k.diameter, k.aspect_ratio, k.density);
}

// Tip-to-tip length of a kind: twice its largest semi-axis.
double particle_length(const ParticleKindConfig& k) { return 2 * shape_of(k).bounding_radius; }

double smallest_semi_axis(const ParticleKindConfig& k) {
  const Shape s = shape_of(k);
  return std::min({s.semi_axes.x, s.semi_axes.y, s.semi_axes.z});
}

// The gas cells' size along x, y and z [m].
Vec3 gas_cell_size(const CaseConfig& c) {
  return {c.domain.width / c.gas.cells_x, c.domain.thickness / c.gas.cells_y, c.domain.height / c.gas.cells_z};
}

void check_combinations(const std::string& source, const CaseConfig& c) {
  double length = 0;
  double diameter = 0;
  for (const auto& k : c.particles) {
    length = std::max(length, particle_length(k));
    diameter = std::max(diameter, k.diameter);
  }
  const std::string len = format_number(length);
  const double skin = c.neighbor.skin * diameter;
  const DomainConfig& d = c.domain;

  // The minimum image convention holds only while no pair can interact across both images.
  if (d.periodic_y && !(d.thickness > 2 * (length + skin))) {
    fail_at(source, "domain.thickness",
            "the periodic thickness must exceed 2 x (largest particle length + skin) = 2 x (" + len + " + " +
                format_number(skin) + ") = " + format_number(2 * (length + skin)) + " m, got " +
                format_number(d.thickness));
  }
  const auto at_least_two_lengths = [&](const std::string& key, double extent) {
    if (extent < 2 * length) {
      fail_at(source, "domain." + key,
              "must be at least 2 particle lengths (2 x " + len + " = " + format_number(2 * length) +
                  " m), got " + format_number(extent));
    }
  };
  at_least_two_lengths("width", d.width);
  if (!d.periodic_y) at_least_two_lengths("thickness", d.thickness);
  at_least_two_lengths("height", d.height);

  const InsertionConfig& in = c.insertion;
  if (!(in.region_bottom < d.height)) {
    fail_at(source, "insertion.region_bottom",
            "must lie inside the domain (below domain.height = " + format_number(d.height) + "), got " +
                format_number(in.region_bottom));
  }
  if (in.region_top != 0) {
    if (in.region_top <= in.region_bottom) {
      fail_at(source, "insertion.region_top",
              "must be above insertion.region_bottom = " + format_number(in.region_bottom) +
                  " (or 0 for automatic), got " + format_number(in.region_top));
    }
    if (in.region_top > d.height) {
      fail_at(source, "insertion.region_top",
              "must lie inside the domain (at most domain.height = " + format_number(d.height) + "), got " +
                  format_number(in.region_top));
    }
    if (in.region_top - in.region_bottom < length) {
      fail_at(source, "insertion.region_top",
              "the insertion region must be at least one particle length (" + len + " m) tall, got " +
                  format_number(in.region_top - in.region_bottom));
    }
  }

  // The van der Waals law is the near-contact form, accurate to O(h/a) with a the semi-axis; a
  // cut-off beyond a tenth of the thinnest semi-axis is outside it (and bloats the pair list).
  double thinnest = kInf;
  for (const auto& k : c.particles) thinnest = std::min(thinnest, smallest_semi_axis(k));
  const double cutoff_limit = 0.1 * thinnest;
  const auto within_law = [&](const std::string& key, double h) {
    if (h > cutoff_limit) {
      fail_at(source, "cohesion." + key,
              "must be at most 0.1 x the smallest particle semi-axis (0.1 x " + format_number(thinnest) + " = " +
                  format_number(cutoff_limit) + " m), got " + format_number(h));
    }
  };
  within_law("h_min", c.cohesion.h_min);
  if (c.cohesion.h_max) within_law("h_max", *c.cohesion.h_max);

  if (c.gas.enabled) {
    const GasConfig& g = c.gas;
    const Vec3 cell = gas_cell_size(c);
    const double hx = cell.x, hy = cell.y, hz = cell.z;
    const double narrowest = std::min({hx, g.cells_y > 1 ? hy : hx, hz});
    if (narrowest < length) {
      fail_at(source, "gas.cells",
              "cells of " + format_number(narrowest) + " m are narrower than the longest particle (" + len +
                  " m); a particle must fit in a cell (the seed uses cells of 3 d_p)");
    }
    if (!d.periodic_y && g.cells_y < 2) {
      fail_at(source, "gas.cells", "needs at least 2 cells across the thickness when domain.periodic_y is false");
    }
    if (d.lid) {
      fail_at(source, "domain.lid", "must be false with a gas section: the gas leaves through the open top");
    }
    if (g.probe_height > d.height) {
      fail_at(source, "gas.probe_height",
              "must lie inside the domain (at most domain.height = " + format_number(d.height) + " m), got " +
                  format_number(g.probe_height));
    }
  }

  if (c.settle.enabled && c.gravity.x == 0 && c.gravity.y == 0 && c.gravity.z == 0) {
    fail_at(
        source, "gravity",
        "is zero while settle.enabled is true, so the particles would never settle (give a gravity or set "
        "settle.enabled: false)");
  }
}

// ---------------------------------------------------------------- what the keys imply

// The cut-offs of the cohesion section: h_max as given, or where the force between two spheres of
// the lightest particle's size falls to cutoff_weight_fraction of that particle's weight (never
// beyond 100 h_min in weightlessness), held to the bound a given one has: a tenth of the
// thinnest semi-axis.
double derive_h_max(const std::string& source, const CaseConfig& c, const std::vector<Shape>& shapes) {
  if (c.material.hamaker_constant <= 0) return 0;
  if (c.cohesion.h_max) return *c.cohesion.h_max;
  const Shape* lightest = &shapes.front();
  double thinnest = kInf;
  for (const Shape& s : shapes) {
    if (s.mass < lightest->mass) lightest = &s;
    thinnest = std::min({thinnest, s.semi_axes.x, s.semi_axes.y, s.semi_axes.z});
  }
  const double h_min = c.cohesion.h_min;
  const double weight = lightest->mass * norm(c.gravity);
  double h_max = weight > 0 ? default_vdw_cutoff(c.material.hamaker_constant, 0.5 * lightest->equivalent_diameter,
                                                 weight, c.cohesion.cutoff_weight_fraction, h_min)
                            : 100 * h_min;
  h_max = std::max(h_max, 2 * h_min);
  if (h_max > 0.1 * thinnest) {
    fail_at(source, "cohesion.cutoff_weight_fraction",
            "derives h_max = " + format_number(h_max) + " m, above 0.1 x the smallest particle semi-axis (" +
                format_number(0.1 * thinnest) +
                " m) where the van der Waals law holds; use a larger fraction or give cohesion.h_max");
  }
  return h_max;
}

// The gas step K dt against the explicit terms' limits: viscosity nu dt sum(2/h^2) <= 1/2 and
// advection U/eps dt / h <= 1/2 with eps = 0.3 (a dense bed's interstitial speed); the drag is
// implicit and sets no limit. Each sweep level must last two gas steps.
void check_gas_step(const std::string& source, const CaseConfig& c, Vec3 cell, double dt, double gas_dt) {
  const GasConfig& g = c.gas;
  const double hx = cell.x, hy = cell.y, hz = cell.z;
  const double nu = g.viscosity / g.density;
  double inverse_h2 = 1 / (hx * hx) + 1 / (hz * hz);
  if (g.cells_y > 1) inverse_h2 += 1 / (hy * hy);
  const double viscous_limit = 0.25 / (nu * inverse_h2);
  const double h_min = std::min(hx, hz);
  double fastest = g.superficial_velocity;
  for (double v : g.sweep_velocities) fastest = std::max(fastest, v);
  const double advective_limit = fastest > 0 ? 0.5 * h_min * 0.3 / fastest : kInf;
  const double limit = std::min(viscous_limit, advective_limit);
  if (gas_dt > limit) {
    std::ostringstream os;
    os << "the gas step " << g.dem_steps_per_gas_step << " x dt = " << gas_dt << " s exceeds the stable bound "
       << limit << " s (viscous " << viscous_limit << " s, advective " << advective_limit
       << " s at U / 0.3); use at most " << std::max(1LL, static_cast<long long>(limit / dt))
       << " DEM steps per gas step";
    fail_at(source, "gas.dem_steps_per_gas_step", os.str());
  }
  for (double hold : g.sweep_hold_times)
    if (hold < 2 * gas_dt) {
      std::ostringstream os;
      os << hold << " s is shorter than two gas steps (" << 2 * gas_dt
         << " s); each velocity must be held long enough to average over";
      fail_at(source, "gas.sweep.hold_time", os.str());
    }
}

// Masses and moments of inertia must be normal numbers: a density or size at the edge of the
// double range underflows them to zero (or overflows them), and every later division fails.
void check_shapes_representable(const std::string& source, const CaseConfig& c, const std::vector<Shape>& shapes) {
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    const Shape& s = shapes[k];
    const bool normal = std::isnormal(s.mass) && std::isnormal(s.inertia.x) && std::isnormal(s.inertia.y) &&
                        std::isnormal(s.inertia.z) && std::isfinite(s.mass * norm(c.gravity));
    if (!normal)
      fail_at(source, "particles[" + std::to_string(k) + "].density",
              "with the particle's size it gives a mass of " + format_number(s.mass) + " kg and moments of inertia (" +
                  format_number(s.inertia.x) + ", " + format_number(s.inertia.y) + ", " + format_number(s.inertia.z) +
                  ") kg m^2, outside the range of double precision");
  }
}

// A step must not carry a particle at the impact speed further than its smallest semi-axis:
// with a step that long the contact is missed (a Young's modulus near zero derives one).
void check_step_per_distance(const std::string& source, const CaseConfig& c, const DerivedConfig& d, double impact) {
  double smallest = std::numeric_limits<double>::infinity();
  for (const Shape& s : d.shapes) smallest = std::min({smallest, s.semi_axes.x, s.semi_axes.y, s.semi_axes.z});
  if (impact * d.dt <= smallest) return;
  std::ostringstream os;
  os << "dt = " << d.dt << " s carries a particle at the impact speed " << impact << " m/s " << impact * d.dt
     << " m in one step, more than the smallest semi-axis " << smallest << " m; "
     << (c.time.dt ? "use a smaller dt" : "the contacts are far too soft for the particles' mass (against particles[].density)");
  fail_at(source, c.time.dt ? "time.dt" : "material.youngs_modulus", os.str());
}

// Times and intervals become step counts of dt (long long); above this many steps a count is
// refused, so it can neither overflow nor stand for a run that cannot finish.
constexpr double max_step_count = 1e13;

void check_step_counts(const std::string& source, const CaseConfig& c, double dt) {
  const std::pair<const char*, double> times[] = {{"time.end_time", c.time.end_time},
                                                  {"settle.check_interval", c.settle.check_interval},
                                                  {"output.timeseries_interval", c.output.timeseries_interval},
                                                  {"output.snapshot_interval", c.output.snapshot_interval},
                                                  {"output.checkpoint_interval", c.output.checkpoint_interval}};
  for (const auto& [key, seconds] : times) {
    const double steps = seconds / dt;
    if (steps <= max_step_count) continue;
    std::ostringstream os;
    os << seconds << " s is " << steps << " steps of dt = " << dt << " s, above the limit of " << max_step_count
       << " steps";
    if (std::string(key) == "time.end_time") os << (c.time.dt ? "; check time.dt" : "");
    fail_at(source, key, os.str());
  }
  if (!c.gas.enabled) return;
  for (double hold : c.gas.sweep_hold_times)
    if (hold / (c.gas.dem_steps_per_gas_step * dt) > max_step_count)
      fail_at(source, "gas.sweep.hold_time",
              format_number(hold) + " s is more than " + format_number(max_step_count) + " gas steps");
}

// time.approach_speed: gas. A particle moves through the gas no faster than its terminal speed,
// which is at most the Stokes speed of its volume-equivalent sphere (of all bodies of one volume
// the sphere has the least Stokes drag, and drag only grows with Re); the gas carries particles
// at up to about twice the superficial velocity (measured in a slugging 50 um cohesive bed at
// 2 U_mb: the fastest approach was 2.06 U). So u_Stokes of the fastest-settling kind + 2 U_max.
double gas_approach_speed(const CaseConfig& c) {
  double stokes = 0;
  for (const ParticleKindConfig& k : c.particles)
    stokes = std::max(stokes, (k.density - c.gas.density) * norm(c.gravity) * k.diameter * k.diameter /
                                  (18 * c.gas.viscosity));
  double u_max = c.gas.superficial_velocity;
  for (double u : c.gas.sweep_velocities) u_max = std::max(u_max, u);
  return stokes + 2 * u_max;
}

// Shapes, the insertion region, the time step and its bounds (the fastest impact: a fall from the
// top of the insertion region plus the initial speed), h_max, and the gas step.
DerivedConfig derive_case(const std::string& source, const CaseConfig& c) {
  DerivedConfig d;
  std::vector<int> counts;
  for (const ParticleKindConfig& k : c.particles) {
    d.shapes.push_back(shape_of(k));
    counts.push_back(k.count);
  }
  Box box;
  box.hi = {c.domain.width, c.domain.thickness, c.domain.height};
  box.periodic_y = c.domain.periodic_y;
  const InsertionRegion region =
      insertion_region(d.shapes, counts, box, c.insertion.region_bottom, c.insertion.region_top);
  if (region.top <= region.bottom) {
    fail_at(source, "domain.height",
            "the region for particle centres is empty (z from " + format_number(region.bottom) + " to " +
                format_number(region.top) + " m); increase domain.height or lower insertion.region_bottom");
  }
  d.insertion_bottom = region.bottom;
  d.insertion_top = region.top;
  const double fall = region.top - box.lo.z;
  d.fall_speed = std::sqrt(2 * norm(c.gravity) * std::max(fall, 0.0)) + c.insertion.initial_speed;
  // Far beyond any bed (sound speed in air is 343 m/s); it would derive a step of nothing.
  if (!c.time.approach_speed && !(d.fall_speed <= 1000))
    fail_at(source, "gravity",
            "a fall from the top of the insertion region (with insertion.initial_speed) reaches " +
                format_number(d.fall_speed) + " m/s, above 1000 m/s; or set time.approach_speed");
  double impact = d.fall_speed;
  if (c.time.approach_speed) {
    impact = *c.time.approach_speed;
    d.approach_speed_source = "time.approach_speed";
  }
  if (c.time.approach_speed_from_gas) {
    d.approach_speed_source = "gas";
    if (!c.gas.enabled)
      fail_at(source, "time.approach_speed", "'gas' takes the speed from the gas section, and this case has none");
    d.gas_approach_speed = gas_approach_speed(c);
    impact = std::min(d.fall_speed, d.gas_approach_speed);
  }
  check_shapes_representable(source, c, d.shapes);
  d.time_step = time_step_bounds(d.shapes, c.material, impact);
  if (!(std::isnormal(d.time_step.critical_time) && d.time_step.critical_time > 0))  // impact is finite here
    fail_at(source, "material.youngs_modulus",
            "with material.density, the particle sizes and gravity it gives a time-step bound of " +
                format_number(d.time_step.critical_time) + " s (approach speed " + format_number(impact) +
                " m/s), not a usable positive number; check those values");
  if (c.time.dt) {
    if (*c.time.dt > d.time_step.max_dt) {
      std::ostringstream os;
      os << *c.time.dt << " s is above the safe bound " << d.time_step.max_dt << " s (half of min(Rayleigh time "
         << d.time_step.rayleigh_time << " s, Hertz time/5 " << d.time_step.hertz_time / 5 << " s at approach speed "
         << d.time_step.impact_speed << " m/s, time.approach_speed)); use a smaller dt or leave it unset";
      fail_at(source, "time.dt", os.str());
    }
    d.dt = *c.time.dt;
  } else {
    d.dt = c.time.safety_factor * d.time_step.critical_time;
  }
  check_step_per_distance(source, c, d, impact);
  check_step_counts(source, c, d.dt);
  d.h_max = derive_h_max(source, c, d.shapes);
  if (c.gas.enabled) {
    d.gas_cell = gas_cell_size(c);
    d.gas_dt = c.gas.dem_steps_per_gas_step * d.dt;
    d.probe_height = c.gas.probe_height > 0 ? c.gas.probe_height : 0.9 * c.domain.height;
    check_gas_step(source, c, d.gas_cell, d.dt, d.gas_dt);
  }
  return d;
}

// ---------------------------------------------------------------- YAML text

std::string line_of(const std::string& text, int line) {
  std::istringstream in(text);
  std::string s;
  for (int i = 0; i <= line && std::getline(in, s); ++i) {
  }
  return s;
}

std::string syntax_error_where(const YAML::Mark& mark) {
  if (mark.is_null()) return "(YAML)";
  return "line " + std::to_string(mark.line + 1) + ", column " + std::to_string(mark.column + 1);
}

// yaml-cpp 0.7 loops forever, allocating, on a stray ',' outside [ ] or { } (jbeder/yaml-cpp
// #1040, fixed upstream by PR #1319): it emits null events without consuming input. A finite
// document has at most a few events per character, so a dry run that counts them stops the
// loop before LoadAll meets it.
class RunawayGuard : public YAML::EventHandler {
 public:
  explicit RunawayGuard(std::size_t budget) : budget_(budget) {}
  const YAML::Mark& mark() const { return mark_; }

  void OnDocumentStart(const YAML::Mark& m) override { tick(m); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { tick(m); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { tick(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t, const std::string&) override {
    tick(m);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    tick(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    tick(m);
  }
  void OnMapEnd() override {}

  struct Stop {};

 private:
  void tick(const YAML::Mark& m) {
    mark_ = m;
    if (++events_ > budget_) throw Stop{};
  }

  std::size_t budget_;
  std::size_t events_ = 0;
  YAML::Mark mark_;
};

void reject_runaway_yaml(const std::string& source, const std::string& text) {
  RunawayGuard guard(4 * text.size() + 64);
  std::istringstream in(text);
  try {
    YAML::Parser parser(in);
    while (parser.HandleNextDocument(guard)) {
    }
  } catch (const RunawayGuard::Stop&) {
    const std::string line = line_of(text, guard.mark().line);
    const auto col = static_cast<std::size_t>(std::max(0, guard.mark().column));
    const std::string what = col < line.size() && std::isgraph(static_cast<unsigned char>(line[col]))
                                 ? "unexpected '" + line.substr(col, 1) + "'"
                                 : "the text cannot be read here";
    fail_at(source, syntax_error_where(guard.mark()), "YAML syntax error: " + what);
  } catch (const YAML::Exception&) {
    // A plain syntax error: LoadAll reports it with its message.
  }
}

YAML::Node load_single_document(const std::string& source, const std::string& text) {
  reject_runaway_yaml(source, text);
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    std::string hint;
    if (!e.mark.is_null()) {
      const std::string line = line_of(text, e.mark.line);
      const std::string indent = line.substr(0, line.find_first_not_of(" \t"));
      if (indent.find('\t') != std::string::npos) hint = " (YAML indents with spaces, not tabs)";
    }
    fail_at(source, syntax_error_where(e.mark), "YAML syntax error: " + e.msg + hint);
  }
  if (docs.empty() || docs[0].IsNull()) {
    fail_at(source, "(top level)",
            "the file holds no settings; a case needs at least particles, domain and time");
  }
  if (docs.size() > 1) {
    fail_at(source, "(top level)",
            "holds " + std::to_string(docs.size()) +
                " YAML documents (separated by '---'); a case file holds one");
  }
  return docs[0];
}

}  // namespace

CaseConfig parse_case(const std::string& yaml_text, const std::string& source_name) {
  const YAML::Node root = load_single_document(source_name, yaml_text);
  CaseConfig c;
  ReadContext context{source_name, ""};
  try {
    c = read_case(context, root);
  } catch (const YAML::Exception& e) {
    // Only reached through a yaml-cpp quirk: reported, never a crash.
    fail_at(source_name, syntax_error_where(e.mark), "YAML error: " + e.msg);
  }
  complete_case(c, source_name);
  c.source_text = yaml_text;
  return c;
}

void complete_case(CaseConfig& c, const std::string& source_name) {
  check_combinations(source_name, c);
  c.derived = derive_case(source_name, c);
}

std::string choice_name(ContactNormal v) { return word_of(v, contact_normals); }
std::string choice_name(DragLaw v) { return word_of(v, drag_laws); }
std::string choice_name(GasStart v) { return word_of(v, gas_starts); }
std::string choice_name(GasTurbulence v) { return word_of(v, gas_turbulences); }

CaseConfig load_case_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw CaseFileError(path + ": cannot read the case file: no such file");
  if (fs::is_directory(path, ec))
    throw CaseFileError(path + ": cannot read the case file: it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CaseFileError(path + ": cannot read the case file: " + std::strerror(errno));
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw CaseFileError(path + ": cannot read the case file: read error");
  CaseConfig c = parse_case(text, path);
  if (c.name.empty()) c.name = fs::path(path).stem().string();
  return c;
}

}  // namespace fluidize
