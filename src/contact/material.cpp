#include "kerf/contact/material.hpp"

namespace kerf {

int MaterialTable::add(Material m) {
  materials_.push_back(std::move(m));
  return size() - 1;
}

int MaterialTable::id(const std::string& name) const {
  for (int i = 0; i < size(); ++i)
    if (materials_[static_cast<std::size_t>(i)].name == name) return i;
  return -1;
}

std::vector<std::string> MaterialTable::names() const {
  std::vector<std::string> out;
  for (const auto& m : materials_) out.push_back(m.name);
  return out;
}

}  // namespace kerf
