// The IDL of nodes/idl declares what the .msg files declare: same fields, same order, same types (and the same
// constants), for the ROS 2 messages (../shared/ros2/msg, skipped when absent) and huygens_msgs (nodes/msg). The wire
// format is CDR of the fields in order, so a swapped or retyped field here is a silent incompatibility with ROS 2:
// the round-trip tests cannot see it (both ends use the same IDL), only this comparison can.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "nodes/interface_files.hpp"

namespace {

namespace fs = std::filesystem;
using namespace huygens::testing;

const fs::path kIdlDir = fs::path(HUYGENS_SOURCE_DIR) / "nodes" / "idl";
const fs::path kHuygensMsgDir = fs::path(HUYGENS_SOURCE_DIR) / "nodes" / "msg";
const fs::path kRosMsgDir = HUYGENS_ROS2_MSG_DIR;

/// pkg/msg/Name of a file .../pkg/msg/Name.ext.
std::string interface_name(const fs::path& file) {
  return file.parent_path().parent_path().filename().string() + "/msg/" + file.stem().string();
}

std::vector<fs::path> files_under(const fs::path& dir, const std::string& ext) {
  std::vector<fs::path> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file() && e.path().extension() == ext) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string describe(const InterfaceDefinition& d) {
  std::string s;
  for (const auto& f : d.fields) s += f.type + " " + f.name + "; ";
  for (const auto& c : d.constants) s += "const " + c.type + " " + c.name + " = " + c.value + "; ";
  return s;
}

/// Checks the IDL of `name` ("pkg/msg/Name") against its .msg file `msg_file`.
void expect_conforms(const std::string& name, const fs::path& msg_file) {
  SCOPED_TRACE(name);
  const std::string pkg = name.substr(0, name.find('/'));
  const std::string stem = name.substr(name.rfind('/') + 1);
  const fs::path idl_file = kIdlDir / pkg / "msg" / (stem + ".idl");
  ASSERT_TRUE(fs::exists(idl_file)) << "no IDL for " << name << " at " << idl_file;
  std::string error;
  const InterfaceDefinition msg = parse_msg(read_text(msg_file.string()), pkg, &error);
  ASSERT_EQ(error, "") << msg_file;
  const auto idl = parse_idl(read_text(idl_file.string()), &error);
  ASSERT_EQ(error, "") << idl_file;
  ASSERT_EQ(idl.size(), 1u) << idl_file << " must declare exactly one struct";
  const std::string dds_name = pkg + "::msg::dds_::" + stem + "_";
  ASSERT_EQ(idl.begin()->first, dds_name) << idl_file;
  const InterfaceDefinition& d = idl.begin()->second;
  ASSERT_EQ(d.fields.size(), msg.fields.size()) << "IDL: " << describe(d) << "\n.msg: " << describe(msg);
  for (std::size_t i = 0; i < d.fields.size(); ++i) {
    EXPECT_EQ(d.fields[i].name, msg.fields[i].name) << "field " << i;
    EXPECT_EQ(d.fields[i].type, msg.fields[i].type) << "field " << i << " (" << msg.fields[i].name << ")";
  }
  ASSERT_EQ(d.constants.size(), msg.constants.size()) << "IDL: " << describe(d) << "\n.msg: " << describe(msg);
  for (std::size_t i = 0; i < d.constants.size(); ++i) {
    EXPECT_EQ(d.constants[i].name, msg.constants[i].name) << "constant " << i;
    EXPECT_EQ(d.constants[i].type, msg.constants[i].type) << "constant " << d.constants[i].name;
    EXPECT_EQ(d.constants[i].value, msg.constants[i].value) << "constant " << d.constants[i].name;
  }
}

TEST(IdlConformance, RosMessagesMatchTheirMsgFiles) {
  const std::vector<fs::path> msgs = files_under(kRosMsgDir, ".msg");
  if (msgs.empty())
    GTEST_SKIP() << "no ROS 2 .msg files at '" << kRosMsgDir.string() << "' (../shared/ros2/msg absent)";
  for (const fs::path& m : msgs) expect_conforms(interface_name(m), m);
}

TEST(IdlConformance, HuygensMessagesMatchTheirMsgFiles) {
  const std::vector<fs::path> msgs = files_under(kHuygensMsgDir, ".msg");
  ASSERT_EQ(msgs.size(), 2u);  // PathParameter, RobotStatus
  for (const fs::path& m : msgs) expect_conforms(interface_name(m), m);
}

// Every IDL file has its .msg (ours in nodes/msg, ROS 2's in ../shared): no wire type without a definition to check.
TEST(IdlConformance, EveryIdlHasItsMsgFile) {
  if (files_under(kRosMsgDir, ".msg").empty()) GTEST_SKIP() << "no ROS 2 .msg files at '" << kRosMsgDir.string() << "'";
  const std::vector<fs::path> idls = files_under(kIdlDir, ".idl");
  EXPECT_EQ(idls.size(), 17u);
  for (const fs::path& f : idls) {
    const std::string name = interface_name(f);
    const fs::path base = name.rfind("huygens_msgs/", 0) == 0 ? kHuygensMsgDir : kRosMsgDir;
    EXPECT_TRUE(fs::exists(base / (name + ".msg"))) << name;
  }
}

// The readers themselves, on text whose answer is known: the comparison above is only as good as they are.
TEST(IdlConformance, MsgReaderMapsTypesAsRos2Does) {
  std::string error;
  const InterfaceDefinition d = parse_msg(
      "# comment\nuint8 A=3  # constant\nfloat64 x 0.5\nint32 i\nuint32 u\nuint8 o\nbool b\nstring s\n"
      "float64[] seq\nfloat64[36] fixed\nstring[] names\nVector3 v\nstd_msgs/Header h\nint16[<=4] bounded\n",
      "geometry_msgs", &error);
  ASSERT_EQ(error, "");
  const std::vector<std::pair<std::string, std::string>> expected = {{"double", "x"},
                                                                     {"long", "i"},
                                                                     {"unsigned long", "u"},
                                                                     {"octet", "o"},
                                                                     {"boolean", "b"},
                                                                     {"string", "s"},
                                                                     {"sequence<double>", "seq"},
                                                                     {"double[36]", "fixed"},
                                                                     {"sequence<string>", "names"},
                                                                     {"geometry_msgs::msg::dds_::Vector3_", "v"},
                                                                     {"std_msgs::msg::dds_::Header_", "h"},
                                                                     {"sequence<short,4>", "bounded"}};
  ASSERT_EQ(d.fields.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(d.fields[i].type, expected[i].first) << i;
    EXPECT_EQ(d.fields[i].name, expected[i].second) << i;
  }
  ASSERT_EQ(d.constants.size(), 1u);
  EXPECT_EQ(d.constants[0].type, "octet");
  EXPECT_EQ(d.constants[0].value, "3");
}

TEST(IdlConformance, IdlReaderReadsModulesStructsArraysAndConstants) {
  std::string error;
  const auto idl = parse_idl(
      "// c\n#include \"x.idl\"\nmodule p { module msg { module dds_ {\n"
      "module S_Constants { const octet A = 3; };\n"
      "struct S_ { /* block */ unsigned long long a; long long b; sequence<p::msg::dds_::T_> c; double d[36];"
      " string e; sequence<string> f; unsigned short g; };\n}; }; };\n",
      &error);
  ASSERT_EQ(error, "");
  ASSERT_EQ(idl.count("p::msg::dds_::S_"), 1u);
  const InterfaceDefinition& d = idl.at("p::msg::dds_::S_");
  const std::vector<std::string> types = {"unsigned long long", "long long", "sequence<p::msg::dds_::T_>",
                                          "double[36]",         "string",    "sequence<string>",
                                          "unsigned short"};
  ASSERT_EQ(d.fields.size(), types.size());
  for (std::size_t i = 0; i < types.size(); ++i) EXPECT_EQ(d.fields[i].type, types[i]) << i;
  ASSERT_EQ(d.constants.size(), 1u);
  EXPECT_EQ(d.constants[0].name, "A");
  EXPECT_NE((parse_idl("module p { struct S_ { double x } ; };", &error), error), "");  // a missing ';' is reported
}

}  // namespace
