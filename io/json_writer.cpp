#include "io/json_writer.hpp"

#include <cmath>
#include <cstdio>
#include <locale>
#include <sstream>

namespace fluidize {

std::string json_quote(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char escaped[8];
          std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
          out += escaped;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string json_number(double value) {
  if (!std::isfinite(value)) return "null";
  // Summaries are read by people: 0.1 rather than 0.10000000000000001, but never a lossy value.
  for (int digits = 15; digits <= 17; ++digits) {
    std::ostringstream out;
    out.imbue(std::locale::classic());
    out.precision(digits);
    out << value;
    std::istringstream back(out.str());
    back.imbue(std::locale::classic());
    double parsed = 0;
    back >> parsed;
    if (parsed == value || digits == 17) return out.str();
  }
  return "null";  // not reached
}

JsonObject& JsonObject::set(const std::string& key, double value) { return set_literal(key, json_number(value)); }
JsonObject& JsonObject::set(const std::string& key, long long value) {
  return set_literal(key, std::to_string(value));
}
JsonObject& JsonObject::set(const std::string& key, bool value) { return set_literal(key, value ? "true" : "false"); }
JsonObject& JsonObject::set(const std::string& key, std::string value) { return set_literal(key, json_quote(value)); }

JsonObject& JsonObject::set(const std::string& key, JsonObject value) {
  return set_member({key, "", std::make_shared<const JsonObject>(std::move(value))});
}

JsonObject& JsonObject::set(const std::string& key, std::vector<double> values) {
  std::string text = "[";
  for (std::size_t k = 0; k < values.size(); ++k) text += (k == 0 ? "" : ", ") + json_number(values[k]);
  return set_literal(key, text + "]");
}

JsonObject& JsonObject::set(const std::string& key, std::vector<std::string> values) {
  std::string text = "[";
  for (std::size_t k = 0; k < values.size(); ++k) text += (k == 0 ? "" : ", ") + json_quote(values[k]);
  return set_literal(key, text + "]");
}

JsonObject& JsonObject::set(const std::string& key, const std::vector<JsonObject>& objects) {
  std::string text = "[";
  for (std::size_t k = 0; k < objects.size(); ++k) {
    std::string one;
    for (char ch : objects[k].dump(0))
      if (ch != '\n') one += ch;  // strings are quoted with \n escaped, so only layout goes
    text += (k == 0 ? "" : ", ") + one;
  }
  return set_literal(key, text + "]");
}

JsonObject& JsonObject::set_literal(const std::string& key, std::string literal) {
  return set_member({key, std::move(literal), nullptr});
}

JsonObject& JsonObject::set_member(Member member) {
  for (Member& existing : members_) {
    if (existing.key == member.key) {
      existing = std::move(member);
      return *this;
    }
  }
  members_.push_back(std::move(member));
  return *this;
}

bool JsonObject::contains(const std::string& key) const {
  for (const Member& m : members_) {
    if (m.key == key) return true;
  }
  return false;
}

void JsonObject::dump_to(std::string& out, int indent, int depth) const {
  if (members_.empty()) {
    out += "{}";
    return;
  }
  const std::string inner(static_cast<std::size_t>(indent * (depth + 1)), ' ');
  out += "{\n";
  for (std::size_t k = 0; k < members_.size(); ++k) {
    const Member& m = members_[k];
    out += inner + json_quote(m.key) + ": ";
    if (m.object) {
      m.object->dump_to(out, indent, depth + 1);
    } else {
      out += m.literal;
    }
    out += k + 1 < members_.size() ? ",\n" : "\n";
  }
  out += std::string(static_cast<std::size_t>(indent * depth), ' ') + "}";
}

std::string JsonObject::dump(int indent) const {
  std::string out;
  dump_to(out, indent < 0 ? 0 : indent, 0);
  return out + "\n";
}

}  // namespace fluidize
