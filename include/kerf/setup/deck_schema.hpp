#pragma once
// The schema of kerf decks: every key, its type, unit, default, allowed range and doc
// line, declared once (doc/deck.md is generated from it by `kerf info --deck-reference`).
#include "kerf/core/schema.hpp"

namespace kerf {

const schema::Section& run_deck_schema();

}  // namespace kerf
