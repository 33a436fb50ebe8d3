kerf_unit_test(test_core SOURCES test_schema.cpp test_deck.cpp DEPENDS kerf_core)
