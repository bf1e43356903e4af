// ROS 2 names on the wire; the rules are rmw's (rmw/src/validate_full_topic_name.c, Humble).
#include "huygens/nodes/names.hpp"

#include <cctype>

namespace huygens::nodes {
namespace {

Status bad(const std::string& what, const std::string& name, const std::string& rule) {
  return Status::BadInput(what + " '" + name + "': " + rule);
}

bool is_alnum(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; }
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

Status validate_absolute(const std::string& what, const std::string& name) {
  if (name.empty()) return bad(what, name, "is empty");
  if (name[0] != '/') return bad(what, name, "must be absolute (start with '/')");
  if (name.back() == '/') return bad(what, name, "must not end with '/'");
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    if (!is_alnum(c) && c != '_' && c != '/') {
      return bad(what, name, "character " + std::to_string(i) + " '" + std::string(1, c) + "' is not [A-Za-z0-9_/]");
    }
    if (c == '/' && i + 1 < name.size()) {
      if (name[i + 1] == '/') return bad(what, name, "contains '//'");
      if (is_digit(name[i + 1])) return bad(what, name, "a token starts with a digit");
    }
  }
  if (name.size() > kMaxTopicNameLength) {
    return bad(
        what, name.substr(0, 20) + "...",
        "is " + std::to_string(name.size()) + " characters long, more than " + std::to_string(kMaxTopicNameLength));
  }
  return Status::Ok();
}

}  // namespace

Status validate_topic_name(const std::string& name) { return validate_absolute("topic", name); }

Status validate_namespace(const std::string& ns) {
  if (ns.empty() || ns == "/") return Status::Ok();
  return validate_absolute("namespace", ns);
}

Status resolve_topic_name(const std::string& ns, const std::string& name, std::string* resolved) {
  if (name.empty()) return bad("topic", name, "is empty");
  if (name[0] == '~' || name.find('{') != std::string::npos) {
    return bad("topic", name, "private names and substitutions are not supported");
  }
  if (name[0] == '/') {
    *resolved = name;
  } else {
    if (Status s = validate_namespace(ns); !s.ok()) return s;
    *resolved = (ns.empty() || ns == "/") ? "/" + name : ns + "/" + name;
  }
  return validate_topic_name(*resolved);
}

std::string dds_topic_name(const std::string& ros_topic) { return std::string(kRosTopicPrefix) + ros_topic; }

std::string dds_type_name(const std::string& ros_type) {
  const std::size_t first = ros_type.find('/');
  if (first == std::string::npos || first == 0) return "";
  const std::size_t second = ros_type.find('/', first + 1);
  if (second == std::string::npos || second == first + 1 || second + 1 == ros_type.size()) return "";
  if (ros_type.find('/', second + 1) != std::string::npos) return "";
  const std::string pkg = ros_type.substr(0, first);
  const std::string sub = ros_type.substr(first + 1, second - first - 1);
  const std::string name = ros_type.substr(second + 1);
  return pkg + "::" + sub + "::dds_::" + name + "_";
}

}  // namespace huygens::nodes
