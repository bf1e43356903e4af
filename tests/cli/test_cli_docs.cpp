// docs/cli.md against the program (issue 24: docs that disagree with the program): every command and subcommand that
// `huygens --help` lists has a section in docs/cli.md, every flag its own `--help` lists appears in that section
// (under one of its names, in backquotes), and every `--flag` the page mentions is a flag of some command.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "run_huygens.hpp"

namespace huygens {
namespace {

struct Help {
  std::vector<std::string> subcommands;
  std::vector<std::vector<std::string>> flags;  ///< per option, its names ("-o", "--out")
};

/// The "Subcommands:" and "Options:" blocks of CLI11's help text.
Help parse_help(const std::string& text) {
  Help help;
  std::istringstream in(text);
  std::string line, block;
  const std::regex name(R"(-{1,2}[A-Za-z0-9][A-Za-z0-9-]*)");
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] != ' ') {
      block = line;
      continue;
    }
    if (line.size() < 3 || line[2] == ' ') continue;  // a continued description
    const std::string first = line.substr(2, line.find(' ', 2) - 2);
    if (block == "Subcommands:") help.subcommands.push_back(first);
    if (block == "Options:" && first[0] == '-') {
      std::vector<std::string> names;
      for (std::sregex_iterator it(first.begin(), first.end(), name), end; it != end; ++it) names.push_back(it->str());
      help.flags.push_back(names);
    }
  }
  return help;
}

struct Heading {
  std::size_t at = 0;
  int level = 0;
  std::string title;
};

/// The text of every section of `doc` whose heading names `command` in backquotes (`huygens track`, `track`), each
/// up to the next heading of the same or a higher level.
std::string sections_of(const std::string& doc, const std::vector<Heading>& headings, const std::string& command) {
  std::string text;
  for (std::size_t i = 0; i < headings.size(); ++i) {
    const std::string& t = headings[i].title;
    if (t.find("`huygens " + command + "`") == std::string::npos &&
        t.find("`huygens " + command + " ") == std::string::npos && t.find("`" + command + "`") == std::string::npos) {
      continue;
    }
    std::size_t end = doc.size();
    for (std::size_t j = i + 1; j < headings.size(); ++j) {
      if (headings[j].level <= headings[i].level) {
        end = headings[j].at;
        break;
      }
    }
    text += doc.substr(headings[i].at, end - headings[i].at);
  }
  return text;
}

bool mentions(const std::string& text, const std::string& flag) {
  for (std::size_t at = text.find("`" + flag); at != std::string::npos; at = text.find("`" + flag, at + 1)) {
    const std::size_t after = at + 1 + flag.size();
    if (after >= text.size() || text[after] == ' ' || text[after] == '`' || text[after] == ',' || text[after] == '=')
      return true;
  }
  return false;
}

class CliDocs : public ::testing::Test {
 protected:
  testing::TempDir dir_{"cli_docs"};
  std::string doc_;
  std::vector<Heading> headings_;
  std::set<std::string> every_flag_;
  std::vector<std::string> failures_;

  void SetUp() override {
    std::ifstream in(std::string(HUYGENS_SOURCE_DIR) + "/docs/cli.md");
    ASSERT_TRUE(in) << "docs/cli.md";
    std::stringstream ss;
    ss << in.rdbuf();
    doc_ = ss.str();
    // Headings: lines "#... title" outside fenced code blocks (whose shell and YAML comments start with '#').
    bool fenced = false;
    for (std::size_t at = 0; at < doc_.size();) {
      std::size_t eol = doc_.find('\n', at);
      if (eol == std::string::npos) eol = doc_.size();
      const std::string line = doc_.substr(at, eol - at);
      if (line.rfind("```", 0) == 0) fenced = !fenced;
      const std::size_t hashes = line.find_first_not_of('#');
      if (!fenced && hashes > 0 && hashes != std::string::npos && line[hashes] == ' ') {
        headings_.push_back({at, static_cast<int>(hashes), line.substr(hashes + 1)});
      }
      at = eol + 1;
    }
  }

  /// Checks `path` (e.g. "node robot") and, depth first, its subcommands.
  void walk(const std::string& path) {
    const testing::RunResult r = testing::run_huygens(dir_, path + (path.empty() ? "" : " ") + "--help");
    ASSERT_EQ(r.exit_code, 0) << path << ": " << r.err;
    const Help help = parse_help(r.out);
    for (const std::vector<std::string>& names : help.flags) every_flag_.insert(names.begin(), names.end());
    if (!path.empty()) {
      const std::string text = sections_of(doc_, headings_, path);
      if (text.empty()) failures_.push_back("huygens " + path + ": no section in docs/cli.md");
      for (const std::vector<std::string>& names : help.flags) {
        if (names.empty() || names.back() == "--help") continue;
        bool found = false;
        for (const std::string& n : names) found = found || mentions(text, n);
        if (!text.empty() && !found)
          failures_.push_back("huygens " + path + " " + names.back() + ": not in its section");
      }
    }
    ASSERT_TRUE(path.empty() || !help.subcommands.empty() || !help.flags.empty()) << path << ": " << r.out;
    for (const std::string& sub : help.subcommands) walk(path.empty() ? sub : path + " " + sub);
  }
};

TEST_F(CliDocs, EveryCommandAndFlagIsDocumentedAndEveryDocumentedFlagExists) {
  walk("");
  ASSERT_GE(every_flag_.size(), 40u);  // the help texts were read
  const std::regex flag(R"(`(--[a-z0-9][a-z0-9-]*[a-z0-9]))");
  for (std::sregex_iterator it(doc_.begin(), doc_.end(), flag), end; it != end; ++it) {
    if (!every_flag_.count(it->str(1)))
      failures_.push_back("docs/cli.md mentions " + it->str(1) + ", no command has it");
  }
  std::set<std::string> unique(failures_.begin(), failures_.end());
  std::string all;
  for (const std::string& f : unique) all += "\n  " + f;
  EXPECT_TRUE(unique.empty()) << unique.size() << " disagreements:" << all;
}

}  // namespace
}  // namespace huygens
