kerf_gtest(test_core SOURCES test_schema.cpp test_deck.cpp DEPENDS kerf_core)
kerf_gtest(test_io SOURCES test_io.cpp DEPENDS kerf_io VTK::IOParallelXML MPI_MAIN)
