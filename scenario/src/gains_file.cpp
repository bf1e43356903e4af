// gains.yaml, read and written (gains_file.hpp).
#include "huygens/scenario/gains_file.hpp"

#include <yaml-cpp/yaml.h>

#include <sstream>

#include "huygens/model/csv.hpp"
#include "huygens/model/input_text.hpp"
#include "huygens/scenario/controller_names.hpp"
#include "scenario_tracking.hpp"
#include "yaml_schema.hpp"

namespace huygens {

Status load_gains_file(const std::string& path, ControllerGains* gains) {
  std::string text;
  if (Status s = read_input_file(path, &text); !s.ok()) return s;
  return parse_gains_file(text, path, gains);
}

Status parse_gains_file(const std::string& yaml_text, const std::string& source_name, ControllerGains* gains) {
  ControllerGains read = *gains;
  try {
    const YAML::Node root = YAML::Load(yaml_text);
    if (!root.IsMap()) {
      schema::fail(root,
                   "a gains file is a map with keys linear, pure_pursuit, bang_bang; got " + schema::kind_of(root));
    }
    read_gains_block(root, "gains", root, &read);
  } catch (const schema::SchemaError& e) {
    return Status::BadInput(schema::location(source_name, e.mark) + e.message);
  } catch (const YAML::Exception& e) {
    return Status::BadInput(schema::location(source_name, e.mark) + "invalid YAML: " + schema::yaml_reason(e));
  }
  *gains = read;
  return Status::Ok();
}

std::string gains_file_text(const std::string& controller, const ControllerGains& gains, const std::string& header) {
  TrackingSettings settings;
  settings.gains = gains;
  std::ostringstream os;
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);) os << "# " << line << "\n";
  os << controller << ":\n";
  for (const auto& [key, value] : controller_gains(controller, settings)) {
    os << "  " << key << ": " << format_csv_number(value) << "\n";
  }
  return os.str();
}

}  // namespace huygens
