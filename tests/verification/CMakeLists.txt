kerf_gtest(test_contact_impacts SOURCES test_contact_impacts.cpp DEPENDS kerf_engine
  LABEL verification MPI_MAIN TIMEOUT 300)
kerf_gtest(test_energy SOURCES test_energy.cpp DEPENDS kerf_engine
  LABEL verification MPI_MAIN TIMEOUT 600)
