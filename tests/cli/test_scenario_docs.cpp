// docs/scenario.md against the parser: every key of every field table (scenario_schema_keys(), and the controllers'
// gain tables) is in the page's table of its block with its unit and default, every key the page's tables list for
// those blocks is accepted, and every YAML example of docs/scenario.md, docs/cli.md and README.md parses as printed
// (a block whose first line is "# fragment" is exempt).
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "huygens/model/csv.hpp"
#include "huygens/scenario/gains_file.hpp"
#include "huygens/scenario/scenario.hpp"
#include "huygens/scenario/schema_keys.hpp"

namespace huygens {
namespace {

std::string read_doc(const std::string& relative) {
  std::ifstream in(std::string(HUYGENS_SOURCE_DIR) + "/" + relative);
  EXPECT_TRUE(in.good()) << relative;
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(' '), e = s.find_last_not_of(' ');
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

std::vector<std::string> cells_of(const std::string& row) {
  std::vector<std::string> cells;
  std::string cell;
  for (std::size_t i = 1; i < row.size(); ++i) {  // row starts with '|'; "\|" is a '|' inside a cell
    if (row[i] == '|' && row[i - 1] != '\\') {
      cells.push_back(trim(cell));
      cell.clear();
    } else {
      cell += row[i];
    }
  }
  return cells;
}

/// The `backticked` words of a cell.
std::vector<std::string> ticked(const std::string& cell) {
  std::vector<std::string> words;
  static const std::regex word("`([^`]+)`");
  for (auto it = std::sregex_iterator(cell.begin(), cell.end(), word); it != std::sregex_iterator(); ++it)
    words.push_back((*it)[1]);
  return words;
}

/// The page's unit spelled as the parser's messages spell it: m/s² -> m/s^2, N·m -> N m, — -> "".
std::string normalised_unit(std::string unit) {
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{{"²", "^2"}, {"·", " "}}) {
    for (std::size_t at = unit.find(from); at != std::string::npos; at = unit.find(from))
      unit.replace(at, from.size(), to);
  }
  return unit == "—" ? "" : unit;
}

struct DocRow {
  std::set<std::string> keys;
  std::string unit, default_text;
  bool has_unit = false, has_default = false;
};

/// The page's key tables by block: a table whose header starts with "key", under the nearest heading or
/// paragraph that starts with a `block` name ("## `limits`", "`fleet.gains` (docs/fleet.md ..."), and the rows of
/// `path`'s table "segment | key | ..." as blocks path.TYPE.
std::map<std::string, std::vector<DocRow>> doc_tables(const std::string& text) {
  std::map<std::string, std::vector<DocRow>> tables;
  std::string block, segment;
  std::vector<std::string> header;
  static const std::regex heading("^#+ `([^`]+)`.*"), paragraph("^`([A-Za-z0-9_.\\[\\]]+)`( \\(|:).*");
  for (const std::string& line : lines_of(text)) {
    std::smatch m;
    if (line.rfind("|", 0) != 0) {
      header.clear();
      if (std::regex_match(line, m, heading) || std::regex_match(line, m, paragraph)) block = m[1];
      if (line.rfind("#", 0) == 0 && !std::regex_match(line, heading)) block.clear();
      continue;
    }
    const std::vector<std::string> cells = cells_of(line);
    if (header.empty()) {
      header = cells;
      continue;
    }
    if (cells.empty() || cells[0].rfind("---", 0) == 0) continue;
    // `path`'s table has a column "segment" before "key": its rows are blocks path.TYPE (empty: the row above's)
    const bool by_segment = header.size() > 1 && header[0] == "segment" && header[1] == "key";
    if (by_segment && !ticked(cells[0]).empty()) segment = "path." + ticked(cells[0])[0];
    if (!(header[0] == "key" && !block.empty()) && !by_segment) continue;
    const std::size_t key_column = by_segment ? 1 : 0;
    DocRow row;
    for (const std::string& k : ticked(cells[key_column])) row.keys.insert(k);
    for (std::size_t i = key_column + 1; i < header.size() && i < cells.size(); ++i) {
      if (header[i] == "unit") row.unit = normalised_unit(cells[i]), row.has_unit = true;
      if (header[i] == "default") row.default_text = cells[i], row.has_default = true;
    }
    tables[by_segment ? segment : block].push_back(row);
  }
  return tables;
}

/// The gain tables of the kinematic controllers (tracking/controller_registry.hpp) as doc blocks
/// "tracking.gains.NAME": key -> default.
std::map<std::string, std::map<std::string, std::string>> gain_tables() {
  std::map<std::string, std::map<std::string, std::string>> out;
  ControllerGains defaults;
  for (const ControllerRow& row : controller_registry()) {
    if (!row.gains) continue;
    for (const GainSlot& slot : row.gains(defaults))
      out[std::string("tracking.gains.") + row.name][slot.name] = format_csv_number(*slot.value);
  }
  return out;
}

const std::map<std::string, std::vector<DocRow>>& scenario_doc() {
  static const auto tables = doc_tables(read_doc("docs/scenario.md"));
  return tables;
}

const DocRow* find_row(const std::string& block, const std::string& key) {
  const auto it = scenario_doc().find(block);
  if (it == scenario_doc().end()) return nullptr;
  for (const DocRow& row : it->second)
    if (row.keys.count(key)) return &row;
  return nullptr;
}

/// True when `cell` is `word` or starts with it followed by a space ("4096 (`identify`: none ...)").
bool starts_with_word(const std::string& cell, const std::string& word) {
  return cell.rfind(word, 0) == 0 && (cell.size() == word.size() || cell[word.size()] == ' ');
}

TEST(ScenarioDocs, EveryTableKeyIsOnThePageWithItsUnitAndDefault) {
  ASSERT_GT(scenario_schema_keys().size(), 80u);
  for (const SchemaKey& k : scenario_schema_keys()) {
    const DocRow* row = find_row(k.block, k.key);
    ASSERT_NE(row, nullptr) << "docs/scenario.md has no row for " << k.block << "." << k.key;
    if (k.angle) EXPECT_TRUE(row->keys.count(k.key + "_deg")) << k.block << "." << k.key << "_deg";
    ASSERT_TRUE(row->has_unit) << k.block << "." << k.key << ": the table has no unit column";
    EXPECT_EQ(row->unit, k.angle ? "rad / deg" : k.unit) << k.block << "." << k.key;
    ASSERT_TRUE(row->has_default) << k.block << "." << k.key << ": the table has no default column";
    EXPECT_TRUE(starts_with_word(row->default_text, k.default_text))
        << k.block << "." << k.key << ": default '" << k.default_text << "', the page says '" << row->default_text
        << "'";
  }
  for (const auto& [block, gains] : gain_tables()) {
    for (const auto& [key, default_text] : gains) {
      const DocRow* row = find_row(block, key);
      ASSERT_NE(row, nullptr) << "docs/scenario.md has no row for " << block << "." << key;
      ASSERT_TRUE(row->has_default) << block;
      EXPECT_EQ(row->default_text, default_text) << block << "." << key;
    }
  }
}

TEST(ScenarioDocs, EveryKeyThePageListsForATableBlockIsAccepted) {
  std::map<std::string, std::set<std::string>> accepted;
  for (const SchemaKey& k : scenario_schema_keys()) {
    accepted[k.block].insert(k.key);
    if (k.angle) accepted[k.block].insert(k.key + "_deg");
  }
  for (const auto& [block, gains] : gain_tables())
    for (const auto& [key, value] : gains) accepted[block].insert(key);
  int checked = 0;
  for (const auto& [block, rows] : scenario_doc()) {
    const auto known = accepted.find(block);
    if (known == accepted.end()) continue;  // robot.dynamics (model/ tests), tracking.plant, synchronization
    for (const DocRow& row : rows) {
      for (const std::string& key : row.keys) {
        EXPECT_TRUE(known->second.count(key))
            << "docs/scenario.md lists " << block << "." << key << ", which the parser does not accept";
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 80);
}

/// The ```yaml blocks of `text` with the line each starts on.
std::vector<std::pair<int, std::string>> yaml_blocks(const std::string& text) {
  std::vector<std::pair<int, std::string>> blocks;
  int number = 0, start = 0;
  bool inside = false;
  std::string block;
  for (const std::string& line : lines_of(text)) {
    ++number;
    if (!inside && line.rfind("```yaml", 0) == 0) {
      inside = true;
      start = number + 1;
      block.clear();
    } else if (inside && line.rfind("```", 0) == 0) {
      inside = false;
      blocks.emplace_back(start, block);
    } else if (inside) {
      block += line + "\n";
    }
  }
  return blocks;
}

TEST(ScenarioDocs, EveryYamlExampleParsesAsPrinted) {
  int parsed = 0;
  for (const std::string doc : {"docs/scenario.md", "docs/cli.md", "README.md"}) {
    for (const auto& [line, yaml] : yaml_blocks(read_doc(doc))) {
      if (yaml.rfind("# fragment", 0) == 0) continue;
      const std::string name = doc + ":" + std::to_string(line);
      Status status;
      if (yaml.rfind("robot:", 0) == 0 && yaml.find("\nlimits:") == std::string::npos) {
        status = parse_robot_file(yaml, name).status;  // a robot file
      } else if (yaml.find("\nlinear:") != std::string::npos || yaml.rfind("linear:", 0) == 0) {
        ControllerGains gains;
        status = parse_gains_file(yaml, name, &gains);  // a gains file
      } else {
        status = parse_scenario(yaml, name).status;
      }
      EXPECT_TRUE(status.ok()) << status.message;
      ++parsed;
    }
  }
  EXPECT_GE(parsed, 5);
}

}  // namespace
}  // namespace huygens
