#pragma once
// Verlet pair list in canonical order, plus the contact history of each listed pair.
//
// Rows follow `order`: the local particles (owned and ghost) sorted by global id. Row k
// lists the partners of particle order[k] that have a larger global id, sorted by global
// id, never two ghosts. A force loop that walks rows in order and adds each pair force
// to both particles therefore sums every particle's pair forces in partner-id order, on
// any number of ranks: the basis of rank-count-independent bits (doc/architecture.md).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace kerf {

struct PairList {
  int stride = 0;                        ///< history doubles per pair
  std::vector<std::uint32_t> order;      ///< local index of row k
  std::vector<std::uint32_t> row_start;  ///< order.size() + 1 offsets into partner
  std::vector<std::uint32_t> partner;    ///< local index of the partner
  std::vector<double> history;           ///< stride per pair, zero when not in contact
  /// Bond state of the pairs that have one (bonded runs), kept apart from `history` and
  /// dense, so the contact loop streams only the law's history and the bond pass only
  /// bonds. A history record is the contact part followed by the bond part.
  int bond_stride = 0;
  std::vector<std::uint32_t> bond_entry;  ///< pair index of each bond, ascending (list order)
  std::vector<std::uint32_t> bond_row;    ///< local index of that pair's row particle
  std::vector<double> bond_state;         ///< bond_stride per bond

  std::size_t n_pairs() const { return partner.size(); }
  std::size_t n_bonds() const { return bond_entry.size(); }
  double* bond(std::size_t k) { return bond_state.data() + k * static_cast<std::size_t>(bond_stride); }
  const double* bond(std::size_t k) const {
    return bond_state.data() + k * static_cast<std::size_t>(bond_stride);
  }
  /// Appends a bond slot for pair `entry` of row particle `row` (in list order).
  double* add_bond(std::uint32_t entry, std::uint32_t row) {
    bond_entry.push_back(entry);
    bond_row.push_back(row);
    bond_state.resize(bond_state.size() + static_cast<std::size_t>(bond_stride), 0.0);
    return bond(bond_entry.size() - 1);
  }
  double* hist(std::size_t pair) { return history.data() + pair * static_cast<std::size_t>(stride); }
  const double* hist(std::size_t pair) const {
    return history.data() + pair * static_cast<std::size_t>(stride);
  }
  void clear() {
    order.clear();
    row_start.assign(1, 0);
    partner.clear();
    history.clear();
    bond_entry.clear();
    bond_row.clear();
    bond_state.clear();
  }
};

/// Particles near one wall or tool (owned only, in local-index = global-id order) and
/// the history of each of those contacts.
///
/// A mesh tool (several contacts per particle) has `slots` contact slots per listed
/// particle, each with the mesh feature it touches (-1 when free) and its own history,
/// and the candidate triangles of each listed particle (cand_start/cand, found at list
/// time within radius + skin).
struct SurfaceList {
  int stride = 0;
  int slots = 1;
  std::vector<std::uint32_t> particle;
  std::vector<double> history;  ///< stride per slot, slots per particle
  std::vector<std::int32_t> feature;
  std::vector<std::uint32_t> cand_start, cand;
  double* hist(std::size_t k) { return history.data() + k * static_cast<std::size_t>(stride); }
  double* slot_hist(std::size_t k, int slot) {
    return history.data() + (k * static_cast<std::size_t>(slots) + static_cast<std::size_t>(slot)) *
                                static_cast<std::size_t>(stride);
  }
};

}  // namespace kerf
