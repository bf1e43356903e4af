#pragma once
// Readers of ROS 2 .msg files and of the IDL subset nodes/idl uses, both into one form (header-only), so that
// test_idl_conformance.cpp can compare them field by field: a type is written as the IDL names it, e.g. "double",
// "unsigned long", "string", "sequence<double>", "double[36]", "geometry_msgs::msg::dds_::Vector3_".
// The .msg mapping is ROS 2's (rosidl_generator_dds_idl): float64 -> double, int32 -> long, uint32 -> unsigned long,
// uint8 -> octet, string -> string, T[] -> sequence<T>, T[N] -> T[N], T[<=N] -> sequence<T, N>, pkg/Name ->
// pkg::msg::dds_::Name_ (Name alone: the file's own package). Defaults of fields are not part of the wire format and
// are dropped; constants (NAME=VALUE) are kept.
#include <cctype>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace huygens::testing {

struct InterfaceField {
  std::string type;
  std::string name;
};
struct InterfaceConstant {
  std::string type;
  std::string name;
  std::string value;
};
struct InterfaceDefinition {
  std::vector<InterfaceField> fields;
  std::vector<InterfaceConstant> constants;
};

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

/// The IDL spelling of a .msg type (without array suffix) in package `pkg`; "" when unknown.
inline std::string idl_type_of_msg(const std::string& t, const std::string& pkg) {
  static const std::map<std::string, std::string> primitive = {{"bool", "boolean"},
                                                               {"byte", "octet"},
                                                               {"char", "uint8"},
                                                               {"float32", "float"},
                                                               {"float64", "double"},
                                                               {"int8", "int8"},
                                                               {"uint8", "octet"},
                                                               {"int16", "short"},
                                                               {"uint16", "unsigned short"},
                                                               {"int32", "long"},
                                                               {"uint32", "unsigned long"},
                                                               {"int64", "long long"},
                                                               {"uint64", "unsigned long long"},
                                                               {"string", "string"},
                                                               {"wstring", "wstring"}};
  if (auto it = primitive.find(t); it != primitive.end()) return it->second;
  if (t.rfind("string<=", 0) == 0) return "string<" + t.substr(8) + ">";
  const auto slash = t.find('/');
  const std::string p = slash == std::string::npos ? pkg : t.substr(0, slash);
  const std::string n = slash == std::string::npos ? t : t.substr(slash + 1);
  if (n.empty() || !std::isupper(static_cast<unsigned char>(n[0]))) return "";
  return p + "::msg::dds_::" + n + "_";
}

/// Reads a .msg of package `pkg`. `error` gets the first line it cannot read (and the result is then partial).
inline InterfaceDefinition parse_msg(const std::string& text, const std::string& pkg, std::string* error) {
  InterfaceDefinition d;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    line = trim(line.substr(0, line.find('#')));
    if (line.empty()) continue;
    std::string type, rest;
    std::istringstream words(line);
    words >> type;
    std::getline(words, rest);
    rest = trim(rest);
    std::string base = type, suffix;
    if (const auto b = type.find('['); b != std::string::npos) {
      base = type.substr(0, b);
      suffix = type.substr(b);
    }
    std::string idl = idl_type_of_msg(base, pkg);
    if (idl.empty() || rest.empty()) {
      *error = "line " + std::to_string(number) + ": '" + line + "'";
      return d;
    }
    if (const auto eq = rest.find('='); eq != std::string::npos) {  // constant NAME=VALUE
      d.constants.push_back({idl, trim(rest.substr(0, eq)), trim(rest.substr(eq + 1))});
      continue;
    }
    const std::string name = rest.substr(0, rest.find_first_of(" \t"));  // a default value may follow
    if (suffix == "[]") {
      idl = "sequence<" + idl + ">";
    } else if (suffix.rfind("[<=", 0) == 0) {
      idl = "sequence<" + idl + "," + suffix.substr(3, suffix.size() - 4) + ">";
    } else if (!suffix.empty()) {
      idl += suffix;  // [N]
    }
    d.fields.push_back({idl, name});
  }
  return d;
}

/// Tokens of IDL text without comments and preprocessor lines: identifiers (with ::), numbers and punctuation.
inline std::vector<std::string> idl_tokens(const std::string& text) {
  std::string s;
  for (std::size_t i = 0; i < text.size();) {  // drop comments
    if (text.compare(i, 2, "//") == 0) {
      i = text.find('\n', i);
      if (i == std::string::npos) break;
    } else if (text.compare(i, 2, "/*") == 0) {
      i = text.find("*/", i);
      if (i == std::string::npos) break;
      i += 2;
    } else {
      s += text[i++];
    }
  }
  std::vector<std::string> tokens;
  std::istringstream lines(s);
  std::string line;
  while (std::getline(lines, line)) {
    if (trim(line).rfind('#', 0) == 0) continue;  // #include, #ifndef, ...
    for (std::size_t i = 0; i < line.size();) {
      const char c = line[i];
      if (std::isspace(static_cast<unsigned char>(c))) {
        ++i;
      } else if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == ':' || c == '-' || c == '.') {
        std::size_t j = i;
        while (j < line.size() && (std::isalnum(static_cast<unsigned char>(line[j])) || line[j] == '_' ||
                                   line[j] == ':' || line[j] == '-' || line[j] == '.')) {
          ++j;
        }
        tokens.push_back(line.substr(i, j - i));
        i = j;
      } else {
        tokens.push_back(std::string(1, c));
        ++i;
      }
    }
  }
  return tokens;
}

/// Reads the structs (and their Name_Constants modules) of IDL text, by fully scoped name
/// ("geometry_msgs::msg::dds_::Twist_"). `error` gets the first construct it cannot read.
inline std::map<std::string, InterfaceDefinition> parse_idl(const std::string& text, std::string* error) {
  std::map<std::string, InterfaceDefinition> out;
  const std::vector<std::string> t = idl_tokens(text);
  std::size_t i = 0;
  auto at = [&](std::size_t k) -> std::string { return k < t.size() ? t[k] : std::string(); };
  auto expect = [&](const std::string& what) {
    if (at(i) != what) {
      if (error->empty()) *error = "expected '" + what + "' at token " + std::to_string(i) + ", found '" + at(i) + "'";
      i = t.size();
      return false;
    }
    ++i;
    return true;
  };
  std::function<std::string()> type;
  type = [&]() -> std::string {
    std::string w = at(i++);
    if (w == "unsigned") {
      w += " " + at(i++);
      if (at(i) == "long" && w == "unsigned long") w += " " + at(i++);
    } else if (w == "long" && at(i) == "long") {
      w += " " + at(i++);
    } else if (w == "sequence") {
      expect("<");
      std::string inner = type();
      if (at(i) == ",") {
        ++i;
        inner += "," + at(i++);
      }
      expect(">");
      return "sequence<" + inner + ">";
    } else if (w == "string" && at(i) == "<") {
      ++i;
      w += "<" + at(i++) + ">";
      expect(">");
    }
    return w;
  };
  std::vector<std::string> scope;
  auto scoped = [&](const std::string& name) {
    std::string s;
    for (const std::string& m : scope) s += m + "::";
    return s + name;
  };
  while (i < t.size() && error->empty()) {
    const std::string w = at(i);
    if (w == "module") {
      scope.push_back(at(i + 1));
      i += 2;
      expect("{");
    } else if (w == "}") {
      ++i;
      expect(";");
      if (scope.empty()) *error = "unbalanced '}'";
      if (!scope.empty()) scope.pop_back();
    } else if (w == "const") {  // in module Name_Constants: a constant of struct Name_
      ++i;
      InterfaceConstant c;
      c.type = type();
      c.name = at(i++);
      expect("=");
      c.value = at(i++);
      expect(";");
      std::string owner = scope.empty() ? "" : scope.back();
      const std::string suffix = "_Constants";
      if (owner.size() <= suffix.size() || owner.compare(owner.size() - suffix.size(), suffix.size(), suffix) != 0) {
        *error = "constant " + c.name + " outside a Name_Constants module";
        break;
      }
      owner = owner.substr(0, owner.size() - suffix.size()) + "_";
      scope.pop_back();
      out[scoped(owner)].constants.push_back(c);
      scope.push_back(owner.substr(0, owner.size() - 1) + suffix);
    } else if (w == "struct") {
      const std::string name = scoped(at(i + 1));
      i += 2;
      expect("{");
      InterfaceDefinition& d = out[name];
      while (i < t.size() && at(i) != "}") {
        InterfaceField f;
        f.type = type();
        f.name = at(i++);
        if (at(i) == "[") {
          f.type += "[" + at(i + 1) + "]";
          i += 2;
          expect("]");
        }
        expect(";");
        d.fields.push_back(f);
      }
      expect("}");
      expect(";");
    } else {
      *error = "unexpected '" + w + "' at token " + std::to_string(i);
    }
  }
  if (error->empty() && !scope.empty()) *error = "module " + scope.back() + " not closed";
  return out;
}

}  // namespace huygens::testing
