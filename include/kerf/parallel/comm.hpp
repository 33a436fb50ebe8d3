#pragma once
// Thin MPI wrapper: the only place besides the exchange plans that calls MPI directly.
#include <mpi.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "kerf/core/error.hpp"

namespace kerf {

class Comm {
 public:
  Comm() = default;
  explicit Comm(MPI_Comm comm);

  MPI_Comm raw() const { return comm_; }
  int rank() const { return rank_; }
  int size() const { return size_; }
  bool root() const { return rank_ == 0; }

  double sum(double v) const;
  double max(double v) const;
  double min(double v) const;
  std::int64_t sum(std::int64_t v) const;
  std::int64_t max(std::int64_t v) const;
  void sum_in_place(std::vector<double>& v) const;
  void sum_in_place(std::vector<std::int64_t>& v) const;
  void max_in_place(std::vector<double>& v) const;
  bool any(bool v) const;
  void barrier() const;
  /// Broadcast a vector from root (resizes on the others).
  template <class T>
  void broadcast(std::vector<T>& v, int root = 0) const {
    std::uint64_t n = v.size();
    MPI_Bcast(&n, 1, MPI_UINT64_T, root, comm_);
    v.resize(n);
    if (n) MPI_Bcast(v.data(), static_cast<int>(n * sizeof(T)), MPI_BYTE, root, comm_);
  }
  /// Runs f on the root only. An InputError there is rethrown on every rank, so no rank
  /// is left waiting in a collective that the root never reaches.
  template <class F>
  void on_root(F&& f) const {
    std::vector<char> failed(1, 0), key, message;
    if (root()) {
      try {
        f();
      } catch (const InputError& e) {
        failed[0] = 1;
        key.assign(e.key_path().begin(), e.key_path().end());
        message.assign(e.message().begin(), e.message().end());
      }
    }
    broadcast(failed);
    if (failed[0] == 0) return;
    broadcast(key);
    broadcast(message);
    throw InputError(std::string(key.begin(), key.end()), std::string(message.begin(), message.end()));
  }
  /// Every rank sends bytes[r] to rank r; returns what each rank sent to this one.
  std::vector<std::vector<std::byte>> all_to_all(const std::vector<std::vector<std::byte>>& bytes) const;
  /// Concatenation of every rank's bytes on every rank, in rank order.
  std::vector<std::byte> all_gather(const std::vector<std::byte>& bytes) const;

 private:
  MPI_Comm comm_ = MPI_COMM_WORLD;
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace kerf
