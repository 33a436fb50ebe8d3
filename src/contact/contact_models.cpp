#include "kerf/contact/contact_models.hpp"

#include "kerf/core/error.hpp"

namespace kerf {

ContactModel contact_model_from_name(const std::string& name) {
  for (const auto& info : kContactModels)
    if (info.name == name) return info.model;
  throw Error("unknown contact model '" + name + "'");
}

std::string_view contact_model_name(ContactModel model) {
  for (const auto& info : kContactModels)
    if (info.model == model) return info.name;
  return "?";
}

}  // namespace kerf
