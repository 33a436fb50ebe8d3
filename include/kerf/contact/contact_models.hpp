#pragma once
// The one table of contact laws. Adding a law: write its header (a struct like
// HertzMindlin), add one row to kContactModels and one case to dispatch_contact_model().
#include <array>
#include <string>
#include <string_view>

#include "kerf/contact/hertz_mindlin.hpp"
#include "kerf/contact/linear_spring.hpp"

namespace kerf {

enum class ContactModel { HertzMindlin, Linear };

struct ContactModelInfo {
  std::string_view name;
  ContactModel model;
  std::string_view doc;
};

inline constexpr std::array kContactModels = {
    ContactModelInfo{HertzMindlin::kName, ContactModel::HertzMindlin,
                     "Hertz normal, Mindlin tangential spring with history, restitution damping, "
                     "Coulomb friction (LIGGGHTS hertz/tangential history)"},
    ContactModelInfo{LinearSpring::kName, ContactModel::Linear,
                     "linear spring-dashpot normal and tangential, Coulomb friction"},
};

/// Calls f(Law{}) with the law type of `model`, so kernels are compiled per law.
template <class F>
decltype(auto) dispatch_contact_model(ContactModel model, F&& f) {
  switch (model) {
    case ContactModel::Linear:
      return f(LinearSpring{});
    case ContactModel::HertzMindlin:
    default:
      return f(HertzMindlin{});
  }
}

ContactModel contact_model_from_name(const std::string& name);  ///< throws Error if unknown
std::string_view contact_model_name(ContactModel model);

}  // namespace kerf
