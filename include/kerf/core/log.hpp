#pragma once
// Rank-aware logging: info() prints on rank 0 only, warn() on every rank that calls it.
#include <string>

namespace kerf::log {

/// Set once after MPI is up; before that every process counts as rank 0.
void set_rank(int rank);
int rank();
void set_quiet(bool quiet);

void info(const std::string& line);
void warn(const std::string& line);
/// Unconditional, on any rank (fatal diagnostics).
void error(const std::string& line);

}  // namespace kerf::log
