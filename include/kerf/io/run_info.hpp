#pragma once
// run.json: the resolved deck, version, ranks, timings and the model choices made.
#include <filesystem>

#include <yaml-cpp/yaml.h>
#include <nlohmann/json.hpp>

namespace kerf {

/// YAML tree -> JSON with numbers, booleans and strings typed as YAML 1.2 core schema reads them.
nlohmann::json yaml_to_json(const YAML::Node& node);
/// Writes pretty JSON via a temporary file and rename.
void write_json_file(const std::filesystem::path& file, const nlohmann::json& j);

}  // namespace kerf
