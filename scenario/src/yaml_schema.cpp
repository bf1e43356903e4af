#include "yaml_schema.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "huygens/model/format_number.hpp"

namespace huygens::schema {
namespace {

constexpr std::size_t kMaxSuggestionDistance = 2;  ///< edit distance within which a typo is named
constexpr double kRadPerDeg = M_PI / 180.0;

/// Levenshtein distance (insertions, deletions, substitutions).
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string join(const Keys& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

}  // namespace

std::string location(const std::string& source, const YAML::Mark& mark) {
  if (mark.is_null()) return source + ": ";
  return source + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1) + ": ";
}

std::string yaml_reason(const YAML::Exception& e) { return excerpt(e.msg, kExcerptMessageChars); }

void fail(const YAML::Node& at, const std::string& message) {
  throw SchemaError{at.IsDefined() ? at.Mark() : YAML::Mark::null_mark(), message};
}

std::string kind_of(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a map";
  return "'" + excerpt(node.Scalar()) + "'";
}

std::string text_of(const YAML::Node& node) { return node.IsScalar() ? excerpt(node.Scalar()) : kind_of(node); }

bool is_quoted(const YAML::Node& node) { return node.IsScalar() && node.Tag() == "!"; }  // yaml-cpp: "?" if plain

bool decode_number(const YAML::Node& node, double* value) {
  return node.IsScalar() && !is_quoted(node) && YAML::convert<double>::decode(node, *value);
}

bool decode_integer(const YAML::Node& node, int* value) {
  return node.IsScalar() && !is_quoted(node) && YAML::convert<int>::decode(node, *value);
}

std::string suggestion(const std::string& word, const Keys& known, const std::string& kind) {
  const std::string* best = nullptr;
  std::size_t best_distance = kMaxSuggestionDistance + 1;
  for (const std::string& candidate : known) {
    const std::size_t d = edit_distance(word, candidate);
    if (d < best_distance) {
      best_distance = d;
      best = &candidate;
    }
  }
  if (best) return "; did you mean '" + *best + "'?";
  return "; known " + kind + ": " + join(known);
}

void check_keys(const YAML::Node& node, const Keys& allowed, const std::string& context, const YAML::Node& owner) {
  if (!node.IsMap()) fail(owner, context + " must be a map of keys (" + join(allowed) + "), got " + kind_of(node));
  std::set<std::string> seen;
  for (const auto& entry : node) {
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : kind_of(entry.first);
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      fail(entry.first, "unknown key '" + excerpt(key) + "' in " + context + suggestion(key, allowed, "keys"));
    }
    if (!seen.insert(key).second) fail(entry.first, "duplicate key '" + excerpt(key) + "' in " + context);
  }
}

YAML::Node key_node(const YAML::Node& map, const std::string& key) {
  for (const auto& entry : map) {
    if (entry.first.IsScalar() && entry.first.Scalar() == key) return entry.first;
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

YAML::Node require_key(const YAML::Node& map, const std::string& key, const std::string& context) {
  const YAML::Node node = map[key];
  if (!node) fail(map, context + ": missing required key '" + key + "'");
  return node;
}

Number read_number(const YAML::Node& map, const std::string& key, const std::string& context, const std::string& unit,
                   std::optional<double> fallback) {
  if (!map[key] && fallback) return {*fallback, YAML::Node(YAML::NodeType::Undefined), key, unit};
  Number n{0.0, require_key(map, key, context), key, unit};
  if (!n.node.IsScalar()) fail(n.node, context + ": " + key + " must be a number, got " + kind_of(n.node));
  if (is_quoted(n.node)) {
    fail(n.node, context + ": " + key + " '" + text_of(n.node) + "' is quoted: write a number without quotes");
  }
  if (!decode_number(n.node, &n.value))
    fail(n.node, context + ": " + key + " '" + text_of(n.node) + "' is not a number");
  require(std::isfinite(n.value), n, context, "must be a finite number");
  return n;
}

double read_positive(const YAML::Node& map, const std::string& key, const std::string& context, const std::string& unit,
                     std::optional<double> fallback) {
  const Number n = read_number(map, key, context, unit, fallback);
  require(n.value > 0.0, n, context, "must be positive");
  return n.value;
}

Number read_angle(const YAML::Node& map, const std::string& key, const std::string& context,
                  std::optional<double> fallback) {
  const std::string key_deg = key + "_deg";
  if (map[key] && map[key_deg]) fail(map[key_deg], context + ": give " + key + " or " + key_deg + ", not both");
  if (map[key_deg]) {
    Number n = read_number(map, key_deg, context, "deg");
    n.value *= kRadPerDeg;
    return n;
  }
  if (!map[key] && !fallback) fail(map, context + ": missing required key '" + key + "' (or '" + key_deg + "')");
  return read_number(map, key, context, "rad", fallback);
}

void require(bool ok, const Number& number, const std::string& context, const std::string& what) {
  if (ok) return;
  const std::string text = number.node.IsDefined() ? text_of(number.node) : format_number(number.value, 6);
  const std::string unit = std::isfinite(number.value) && !number.unit.empty() ? " " + number.unit : "";
  fail(number.node, context + ": " + number.key + " " + text + unit + " " + what);
}

}  // namespace huygens::schema
