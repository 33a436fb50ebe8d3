#include "kerf/parallel/comm.hpp"

#include <limits>
#include <numeric>
#include <string>

#include "kerf/core/error.hpp"

namespace kerf {

Comm::Comm(MPI_Comm comm) : comm_(comm) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
}

double Comm::sum(double v) const {
  double out = 0.0;
  MPI_Allreduce(&v, &out, 1, MPI_DOUBLE, MPI_SUM, comm_);
  return out;
}
double Comm::max(double v) const {
  double out = 0.0;
  MPI_Allreduce(&v, &out, 1, MPI_DOUBLE, MPI_MAX, comm_);
  return out;
}
double Comm::min(double v) const {
  double out = 0.0;
  MPI_Allreduce(&v, &out, 1, MPI_DOUBLE, MPI_MIN, comm_);
  return out;
}
std::int64_t Comm::sum(std::int64_t v) const {
  std::int64_t out = 0;
  MPI_Allreduce(&v, &out, 1, MPI_INT64_T, MPI_SUM, comm_);
  return out;
}
std::int64_t Comm::max(std::int64_t v) const {
  std::int64_t out = 0;
  MPI_Allreduce(&v, &out, 1, MPI_INT64_T, MPI_MAX, comm_);
  return out;
}
void Comm::sum_in_place(std::vector<double>& v) const {
  MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_SUM, comm_);
}
void Comm::sum_in_place(std::vector<std::int64_t>& v) const {
  MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_INT64_T, MPI_SUM, comm_);
}
void Comm::max_in_place(std::vector<double>& v) const {
  MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_MAX, comm_);
}
bool Comm::any(bool v) const {
  int in = v ? 1 : 0, out = 0;
  MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_LOR, comm_);
  return out != 0;
}
void Comm::barrier() const { MPI_Barrier(comm_); }

std::vector<std::vector<std::byte>> Comm::all_to_all(const std::vector<std::vector<std::byte>>& bytes) const {
  std::vector<long long> send_counts(static_cast<std::size_t>(size_)), recv_counts(send_counts.size());
  for (int r = 0; r < size_; ++r)
    send_counts[static_cast<std::size_t>(r)] =
        static_cast<long long>(bytes[static_cast<std::size_t>(r)].size());
  MPI_Alltoall(send_counts.data(), 1, MPI_LONG_LONG, recv_counts.data(), 1, MPI_LONG_LONG, comm_);
  std::vector<std::vector<std::byte>> out(static_cast<std::size_t>(size_));
  std::vector<MPI_Request> reqs;
  for (int r = 0; r < size_; ++r) {
    auto& buf = out[static_cast<std::size_t>(r)];
    buf.resize(static_cast<std::size_t>(recv_counts[static_cast<std::size_t>(r)]));
    if (!buf.empty()) {
      if (buf.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
        throw Error("message of " + std::to_string(buf.size()) + " bytes exceeds the MPI count limit");
      reqs.emplace_back();
      MPI_Irecv(buf.data(), static_cast<int>(buf.size()), MPI_BYTE, r, 7, comm_, &reqs.back());
    }
  }
  for (int r = 0; r < size_; ++r) {
    const auto& buf = bytes[static_cast<std::size_t>(r)];
    if (!buf.empty()) {
      reqs.emplace_back();
      MPI_Isend(buf.data(), static_cast<int>(buf.size()), MPI_BYTE, r, 7, comm_, &reqs.back());
    }
  }
  MPI_Waitall(static_cast<int>(reqs.size()), reqs.data(), MPI_STATUSES_IGNORE);
  return out;
}

std::vector<std::byte> Comm::all_gather(const std::vector<std::byte>& bytes) const {
  int n = static_cast<int>(bytes.size());
  std::vector<int> counts(static_cast<std::size_t>(size_)), displs(counts.size());
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, comm_);
  std::exclusive_scan(counts.begin(), counts.end(), displs.begin(), 0);
  std::vector<std::byte> out(static_cast<std::size_t>(displs.back() + counts.back()));
  MPI_Allgatherv(bytes.data(), n, MPI_BYTE, out.data(), counts.data(), displs.data(), MPI_BYTE, comm_);
  return out;
}

}  // namespace kerf
