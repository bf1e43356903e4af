#pragma once
// Declarative field tables of the scenario schema (private to scenario/src): one table per block, each row a key
// with its unit, the member it sets, its rule and a one-line meaning. The default of a row is the member's value in
// the object it is read into (the struct's own default member initialiser, or what an earlier block set), never a
// restated number. The key checker, the reader and scenario_schema_keys() (the docs test) all derive from the rows.
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "huygens/model/csv.hpp"
#include "huygens/scenario/schema_keys.hpp"
#include "yaml_schema.hpp"

namespace huygens::schema {

/// How a row's value is read and checked.
enum class Rule {
  kCode,          ///< read by the block's own code (a map, a list, a name, a seed, a rule the table cannot say)
  kFinite,        ///< a finite number
  kPositive,      ///< > 0 ("must be positive")
  kNonNegative,   ///< >= 0 ("must be >= 0")
  kAngle,         ///< KEY [rad] or KEY_deg [deg], never both, finite
  kNonZero,       ///< finite, != 0 ("must be nonzero")
  kNonZeroAngle,  ///< kAngle and != 0
};

inline bool is_angle(Rule r) { return r == Rule::kAngle || r == Rule::kNonZeroAngle; }

template <typename T>
struct Field {
  const char* key;
  const char* unit;  ///< as in messages ("m/s^2"); "" for none
  Rule rule;
  double& (*ref)(T&);  ///< the member the row sets (its default is that member's value); nullptr for some kCode rows
  const char* meaning;
  const char* default_note = nullptr;  ///< a derived default in words ("half of `limits`"), for the docs
  bool required = false;
};

template <typename T>
struct Table {
  const char* block;  ///< "limits", "fleet.gains": the context of messages and the docs' table
  std::vector<Field<T>> fields;
};

/// The keys a table accepts, in row order (an angle row gives KEY and KEY_deg).
template <typename T>
Keys keys_of(const Table<T>& table) {
  Keys keys;
  for (const Field<T>& f : table.fields) {
    keys.emplace_back(f.key);
    if (is_angle(f.rule)) keys.push_back(std::string(f.key) + "_deg");
  }
  return keys;
}

/// check_keys with the table's keys; `context` defaults to the table's block.
template <typename T>
void check_table_keys(const YAML::Node& node, const Table<T>& table, const YAML::Node& owner,
                      const std::string& context = "") {
  check_keys(node, keys_of(table), context.empty() ? table.block : context, owner);
}

/// Reads every row with a numeric rule from `node` into *out, in row order; an absent key keeps the member's value
/// (a required row: an error naming it). kCode rows are left to the caller.
template <typename T>
void read_fields(const YAML::Node& node, const Table<T>& table, T* out, const std::string& context = "") {
  const std::string ctx = context.empty() ? table.block : context;
  for (const Field<T>& f : table.fields) {
    if (f.rule == Rule::kCode || !f.ref) continue;
    const bool given = node[f.key] || (is_angle(f.rule) && node[std::string(f.key) + "_deg"]);
    if (!given && !f.required) continue;  // the member keeps its default (unchecked: 0 may mean "derived")
    double& member = f.ref(*out);
    switch (f.rule) {
      case Rule::kAngle:
        member = read_angle(node, f.key, ctx).value;
        break;
      case Rule::kNonZeroAngle:
      case Rule::kNonZero: {
        const Number n =
            f.rule == Rule::kNonZero ? read_number(node, f.key, ctx, f.unit) : read_angle(node, f.key, ctx);
        require(n.value != 0.0, n, ctx, "must be nonzero");
        member = n.value;
        break;
      }
      case Rule::kPositive:
        member = read_positive(node, f.key, ctx, f.unit);
        break;
      case Rule::kNonNegative: {
        const Number n = read_number(node, f.key, ctx, f.unit);
        require(n.value >= 0.0, n, ctx, "must be >= 0");
        member = n.value;
        break;
      }
      default:
        member = read_number(node, f.key, ctx, f.unit).value;
    }
  }
}

/// A row's name in summary.json: the key and its unit in the project's naming (`_per_s` for 1/s, `_Nspm` for N s/m,
/// `_m2` for m^2), "gamma" for a row without a unit.
inline std::string summary_name(const std::string& key, const std::string& unit) {
  if (unit.empty()) return key;
  std::string suffix;
  std::size_t from = 0;
  if (unit.rfind("1/", 0) == 0) {
    suffix = "per_";
    from = 2;
  }
  for (std::size_t i = from; i < unit.size(); ++i) {
    if (unit[i] == '/')
      suffix += 'p';
    else if (unit[i] != ' ' && unit[i] != '^')
      suffix += unit[i];
  }
  return key + "_" + suffix;
}

/// The numeric rows' values in `object`, named by summary_name with `prefix`, in row order.
template <typename T>
SchemaValues values_of(const Table<T>& table, T object, const std::string& prefix = "") {
  SchemaValues out;
  for (const Field<T>& f : table.fields) {
    if (f.ref) out.emplace_back(prefix + summary_name(f.key, f.unit), f.ref(object));
  }
  return out;
}

/// The rows as SchemaKeys, defaults taken from `defaults` (the object a block is read into before any key).
template <typename T>
std::vector<SchemaKey> describe(const Table<T>& table, T defaults = T{}) {
  static const char* const kRuleText[] = {"", "finite", "> 0", ">= 0", "angle", "!= 0", "angle != 0"};
  std::vector<SchemaKey> out;
  for (const Field<T>& f : table.fields) {
    SchemaKey k;
    k.block = table.block;
    k.key = f.key;
    k.unit = f.unit;
    k.rule = kRuleText[static_cast<int>(f.rule)];
    k.meaning = f.meaning;
    k.angle = is_angle(f.rule);
    if (f.required)
      k.default_text = "required";
    else if (f.default_note)
      k.default_text = f.default_note;
    else if (f.ref)
      k.default_text = format_csv_number(f.ref(defaults));
    out.push_back(k);
  }
  return out;
}

}  // namespace huygens::schema
