#pragma once
// Named materials of particles, walls and tools. Which fields a contact law reads is up
// to the law (Hertz-Mindlin: E, nu; linear: the stiffnesses); all laws read restitution,
// friction, cohesion, surface energy and rolling friction.
#include <string>
#include <vector>

#include "kerf/contact/crushing_law.hpp"

namespace kerf {

struct Material {
  std::string name;
  double density = 0.0;               ///< kg/m^3
  double youngs_modulus = 0.0;        ///< Pa
  double poisson_ratio = 0.3;         ///< -
  double restitution = 0.5;           ///< normal coefficient of restitution, (0, 1]
  double friction = 0.5;              ///< Coulomb coefficient, >= 0
  double normal_stiffness = 0.0;      ///< N/m, linear law
  double tangential_stiffness = 0.0;  ///< N/m, linear law (0: 2/7 of normal)
  double cohesion = 0.0;              ///< Pa, cohesion energy density k_c with other particles
  double adhesion = 0.0;              ///< Pa, k_c of a particle of this material on a wall or tool
  double rolling_friction = 0.0;      ///< mu_r, >= 0 (0: no rolling resistance)
  double surface_energy = 0.0;        ///< J/m^2, DMT pull-off 2 pi Gamma R* with other particles
  double wall_surface_energy = 0.0;   ///< J/m^2, Gamma of a particle of this material on a wall or tool
  CrushingLaw crushing;               ///< its grains' crushing strength (never, by default)

  double shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
};

class MaterialTable {
 public:
  int add(Material m);                    ///< returns the material id
  int id(const std::string& name) const;  ///< -1 if absent
  const Material& operator[](int id) const { return materials_[static_cast<std::size_t>(id)]; }
  int size() const { return static_cast<int>(materials_.size()); }
  std::vector<std::string> names() const;

 private:
  std::vector<Material> materials_;
};

}  // namespace kerf
