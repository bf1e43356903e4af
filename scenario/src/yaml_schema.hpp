#pragma once
// Small helpers for strict YAML schemas (private to scenario/src): a key checker that knows the allowed keys
// and suggests the nearest one, and number readers that name the key and the value as written.
// They throw SchemaError, which the parser catches and turns into a Status: nothing leaves scenario/src.
#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "huygens/model/input_text.hpp"  // excerpt(): input text in messages

namespace huygens::schema {

/// A schema or value error at `mark` (0-based line/column, as yaml-cpp gives them).
struct SchemaError {
  YAML::Mark mark;
  std::string message;
};

using Keys = std::vector<std::string>;

/// "FILE:LINE:COL: " with 1-based line and column; "FILE: " when the mark is unknown.
std::string location(const std::string& source, const YAML::Mark& mark);

/// yaml-cpp's reason for a YAML error, fit for a one-line message (it can hold the offending input character:
/// "unknown escape character: \x00").
std::string yaml_reason(const YAML::Exception& e);

/// Throws SchemaError at `at` (or at an unknown place when `at` is undefined).
[[noreturn]] void fail(const YAML::Node& at, const std::string& message);

/// "a list", "a map", "nothing", "'text'": what a node is, for messages (the text as an excerpt: printable, one
/// line, at most kExcerptChars characters of it; model/input_text.hpp).
std::string kind_of(const YAML::Node& node);

/// A scalar's text for messages, as an excerpt (the node's kind when it is not a scalar).
std::string text_of(const YAML::Node& node);

/// True when `node` is quoted ('2', "2"): a string in YAML, whatever its text.
bool is_quoted(const YAML::Node& node);

/// The number of a plain (unquoted) scalar into *value; false for a map, a list, a quoted scalar or text that is
/// not a number. decode_integer: the same for a whole number of int's range.
bool decode_number(const YAML::Node& node, double* value);
bool decode_integer(const YAML::Node& node, int* value);

/// "; did you mean 'length'?" when a known word is within edit distance 2, else "; known KIND: a, b, c".
std::string suggestion(const std::string& word, const Keys& known, const std::string& kind);

/// Requires `node` to be a map whose keys are all in `allowed`, each at most once.
/// `context` names the map in messages ("limits", "segment 2 (line)"); `owner`, the key whose value
/// `node` is, is where a value that is not a map is reported (a null value has no useful mark).
void check_keys(const YAML::Node& node, const Keys& allowed, const std::string& context, const YAML::Node& owner);

/// The key node of `key` in `map` (for its mark), or an undefined node.
YAML::Node key_node(const YAML::Node& map, const std::string& key);

/// The value of the required `key` of `map`.
YAML::Node require_key(const YAML::Node& map, const std::string& key, const std::string& context);

/// A number read from the file, with what is needed to complain about it later.
struct Number {
  double value = 0.0;
  YAML::Node node;   ///< undefined when the default was used
  std::string key;   ///< as written ("angle_deg")
  std::string unit;  ///< unit of `value` as written ("deg"); `value` itself is converted to SI
};

/// The finite number under `key`, or `fallback` when the key is absent (required when there is none).
Number read_number(const YAML::Node& map, const std::string& key, const std::string& context, const std::string& unit,
                   std::optional<double> fallback = std::nullopt);

/// Like read_number, and the number must be > 0.
double read_positive(const YAML::Node& map, const std::string& key, const std::string& context, const std::string& unit,
                     std::optional<double> fallback = std::nullopt);

/// An angle given as `key` [rad] or `key_deg` [deg], never both; `value` in radians.
Number read_angle(const YAML::Node& map, const std::string& key, const std::string& context,
                  std::optional<double> fallback = std::nullopt);

/// Throws "CONTEXT: KEY VALUE UNIT WHAT" at the number unless `ok`.
void require(bool ok, const Number& number, const std::string& context, const std::string& what);

}  // namespace huygens::schema
