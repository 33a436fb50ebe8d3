#include "kerf/io/run_info.hpp"

#include <charconv>
#include <fstream>

#include "kerf/core/error.hpp"

namespace kerf {

nlohmann::json yaml_to_json(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: {
      nlohmann::json j = nlohmann::json::object();
      for (const auto& kv : node) j[kv.first.as<std::string>()] = yaml_to_json(kv.second);
      return j;
    }
    case YAML::NodeType::Sequence: {
      nlohmann::json j = nlohmann::json::array();
      for (const auto& item : node) j.push_back(yaml_to_json(item));
      return j;
    }
    case YAML::NodeType::Scalar: {
      const std::string s = node.Scalar();
      if (node.Tag() == "!") return s;  // quoted in the YAML: a string
      if (s == "true" || s == "True") return true;
      if (s == "false" || s == "False") return false;
      std::int64_t i = 0;
      auto ri = std::from_chars(s.data(), s.data() + s.size(), i);
      if (!s.empty() && ri.ec == std::errc() && ri.ptr == s.data() + s.size()) return i;
      double d = 0.0;
      auto rd = std::from_chars(s.data(), s.data() + s.size(), d);
      if (!s.empty() && rd.ec == std::errc() && rd.ptr == s.data() + s.size()) return d;
      return s;
    }
    default:
      return nullptr;
  }
}

void write_json_file(const std::filesystem::path& file, const nlohmann::json& j) {
  const auto tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw Error("cannot write " + tmp);
    out << j.dump(2) << "\n";
  }
  std::filesystem::rename(tmp, file);
}

}  // namespace kerf
