#pragma once
// walls[i].servo -> Simulation::servos: the servo keys checked against each other and
// against the walls they name (area_from), with the key path in every message.
#include <cstddef>
#include <vector>

#include "kerf/core/deck.hpp"
#include "kerf/setup/simulation.hpp"

namespace kerf {

/// A plane wall of the deck and its surface index, for the servo set-up.
struct PlaneWallItem {
  DeckView deck;
  std::size_t surface = 0;
};

/// Makes a servo wall of every plane wall whose servo.stress is given (after all walls
/// and tools exist, so area_from may name any of them). Throws InputError.
void configure_servo_walls(const std::vector<PlaneWallItem>& planes, Simulation& sim);

}  // namespace kerf
