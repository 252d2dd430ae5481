#pragma once
// A small JSON builder for summary files: objects keep their keys in insertion order, setting
// a key again replaces its value in place, and dump() pretty prints. Non-finite numbers are
// written as null (JSON has no NaN or infinity).
#include <initializer_list>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace fluidize {

class JsonObject {
 public:
  JsonObject& set(const std::string& key, double value);
  JsonObject& set(const std::string& key, long long value);
  JsonObject& set(const std::string& key, int value) { return set(key, static_cast<long long>(value)); }
  JsonObject& set(const std::string& key, bool value);
  JsonObject& set(const std::string& key, std::string value);
  JsonObject& set(const std::string& key, const char* value) { return set(key, std::string(value)); }
  JsonObject& set(const std::string& key, JsonObject value);
  JsonObject& set(const std::string& key, std::vector<double> values);
  JsonObject& set(const std::string& key, std::vector<std::string> values);
  // An array of objects, each on one line.
  JsonObject& set(const std::string& key, const std::vector<JsonObject>& objects);
  // Braced lists, set("axes", {1.0, 2.0}) and set("names", {"a", "b"}), would be ambiguous without these.
  JsonObject& set(const std::string& key, std::initializer_list<double> values) {
    return set(key, std::vector<double>(values));
  }
  JsonObject& set(const std::string& key, std::initializer_list<const char*> values) {
    return set(key, std::vector<std::string>(values.begin(), values.end()));
  }
  // Any other integer type (std::size_t, unsigned, ...), written exactly.
  template <class T, std::enable_if_t<std::is_integral_v<T> && !std::is_same_v<T, bool> &&
                                          !std::is_same_v<T, int> && !std::is_same_v<T, long long>,
                                      int> = 0>
  JsonObject& set(const std::string& key, T value) {
    return set_literal(key, std::to_string(value));
  }
  JsonObject& set_null(const std::string& key) { return set_literal(key, "null"); }

  bool contains(const std::string& key) const;
  std::size_t size() const { return members_.size(); }

  // Pretty printed with `indent` spaces per level, one member per line, arrays on one line.
  std::string dump(int indent = 2) const;

 private:
  // A member holds either finished JSON text (a scalar or an array) or a nested object,
  // which is only laid out at dump() time because its indentation depends on the depth.
  struct Member {
    std::string key;
    std::string literal;
    std::shared_ptr<const JsonObject> object;
  };
  JsonObject& set_literal(const std::string& key, std::string literal);
  JsonObject& set_member(Member member);
  void dump_to(std::string& out, int indent, int depth) const;

  std::vector<Member> members_;
};

// s as a JSON string literal, quotes included: ", \ and control characters escaped, other
// bytes (UTF-8 included) passed through.
std::string json_quote(const std::string& s);

// A finite number in the shortest form that reads back to the same double; "null" otherwise.
std::string json_number(double value);

}  // namespace fluidize
