#include "mpi/mpi_domain.hpp"

#include <mpi.h>

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <unordered_map>

#include "parallel/bisection.hpp"
#include "parallel/grain_records.hpp"

namespace dem::mpi {

namespace {

// Adds the wall time of its scope to a counter.
class Timed {
 public:
  explicit Timed(double& total) : total_(total), t0_(MPI_Wtime()) {}
  ~Timed() { total_ += MPI_Wtime() - t0_; }
  Timed(const Timed&) = delete;
  Timed& operator=(const Timed&) = delete;

 private:
  double& total_;
  double t0_;
};

int as_int(std::size_t n) {
  if (n > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::runtime_error("MPI message larger than 2^31 doubles");
  return static_cast<int>(n);
}

class WorldDomain final : public Domain {
 public:
  WorldDomain() {
    MPI_Comm_dup(MPI_COMM_WORLD, &comm_);
    MPI_Comm_rank(comm_, &rank_);
    MPI_Comm_size(comm_, &ranks_);
  }
  ~WorldDomain() override { MPI_Comm_free(&comm_); }

  int rank() const override { return rank_; }
  int ranks() const override { return ranks_; }

  void claim(ParticleStore& p) override {
    cuts_ = Bisection::fit(std::vector<Vec3>(p.x.begin(), p.x.begin() + static_cast<long>(p.n_local())),
                           std::vector<std::uint32_t>(p.id.begin(), p.id.begin() + static_cast<long>(p.n_local())), ranks_);
    p.strip_ghosts();
    std::vector<bool> mine(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) mine[i] = cuts_.owner(p.x[i]) == rank_;
    p.remove_if_not(mine);
  }

  void rebalance(const ParticleStore& p) override {
    const Timed timed(times_.redistribution);
    std::vector<double> mine;
    mine.reserve(4 * p.n_local());
    for (std::size_t i = 0; i < p.n_local(); ++i) mine.insert(mine.end(), {p.x[i].x, p.x[i].y, p.x[i].z, static_cast<double>(p.id[i])});
    const std::vector<double> all = allgather(mine);
    std::vector<Vec3> x(all.size() / 4);
    std::vector<std::uint32_t> id(all.size() / 4);
    for (std::size_t k = 0; k < x.size(); ++k) {
      x[k] = {all[4 * k], all[4 * k + 1], all[4 * k + 2]};
      id[k] = static_cast<std::uint32_t>(all[4 * k + 3]);
    }
    cuts_ = Bisection::fit(x, id, ranks_);
  }

  void migrate(ParticleStore& p, std::vector<HistoryEntry>& history) override {
    const Timed timed(times_.redistribution);
    if (p.n_ghost) throw std::logic_error("Domain::migrate: strip the ghosts first");
    const std::size_t slots = p.wall_shear.size();
    // Where each leaving grain goes; the histories it takes part in go with it.
    std::vector<std::vector<double>> grains(static_cast<std::size_t>(ranks_)), entries(static_cast<std::size_t>(ranks_));
    std::unordered_map<std::uint32_t, int> leaving;
    std::vector<bool> stays(p.size(), true);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const int to = cuts_.owner(p.x[i]);
      if (to == rank_) continue;
      stays[i] = false;
      leaving[p.id[i]] = to;
      records::pack_grain(p, i, grains[static_cast<std::size_t>(to)]);
    }
    if (!leaving.empty())
      for (const HistoryEntry& e : history)
        for (const std::uint32_t id : {static_cast<std::uint32_t>(e.key >> 32), static_cast<std::uint32_t>(e.key & 0xffffffffu)})
          if (auto it = leaving.find(id); it != leaving.end()) records::pack_history(e, entries[static_cast<std::size_t>(it->second)]);
    p.remove_if_not(stays);

    const std::vector<std::vector<double>> got_grains = alltoall(grains), got_entries = alltoall(entries);
    ParticleStore incoming;
    incoming.wall_shear.assign(slots, {});
    const std::size_t size = records::grain_size(slots);
    for (const auto& buf : got_grains) records::unpack_grains(buf.data(), buf.size() / size, slots, incoming);
    records::merge(p, incoming);
    for (const auto& buf : got_entries)
      for (std::size_t k = 0; k < buf.size(); k += records::kHistorySize) history.push_back(records::unpack_history(&buf[k]));
    records::sort_unique(history);
  }

  void add_ghosts(ParticleStore& p, double reach) override {
    const Timed timed(times_.redistribution);
    if (p.n_ghost) throw std::logic_error("Domain::add_ghosts: the store has ghosts already");
    const double reach2 = reach * reach;
    const Box& me = cuts_.box(rank_);
    neighbours_.clear();
    for (int r = 0; r < ranks_; ++r)
      if (r != rank_ && distance2(me, cuts_.box(r)) < reach2) neighbours_.push_back(r);
    send_.assign(neighbours_.size(), {});
    std::vector<std::vector<double>> out(neighbours_.size());
    for (std::size_t k = 0; k < neighbours_.size(); ++k) {
      const Box& box = cuts_.box(neighbours_[k]);
      for (std::size_t i = 0; i < p.size(); ++i)
        if (distance2(p.x[i], box) < reach2) {
          send_[k].push_back(static_cast<std::uint32_t>(i));
          records::pack_grain(p, i, out[k]);
        }
    }
    const std::vector<std::vector<double>> in = exchange(out);
    const std::size_t slots = p.wall_shear.size(), size = records::grain_size(slots);
    const std::size_t n_local = p.size();
    recv_count_.assign(neighbours_.size(), 0);
    for (std::size_t k = 0; k < in.size(); ++k) {
      recv_count_[k] = in[k].size() / size;
      records::unpack_grains(in[k].data(), recv_count_[k], slots, p);
    }
    p.n_ghost = p.size() - n_local;
  }

  void update_ghosts(ParticleStore& p) override {
    const Timed timed(times_.ghost_updates);
    ++times_.steps_exchanged;
    if (neighbours_.empty()) return;
    send_buf_.resize(neighbours_.size());
    for (std::size_t k = 0; k < neighbours_.size(); ++k) {
      send_buf_[k].clear();
      for (const std::uint32_t i : send_[k]) records::pack_motion(p, i, send_buf_[k]);
    }
    recv_buf_.resize(neighbours_.size());
    for (std::size_t k = 0; k < neighbours_.size(); ++k) recv_buf_[k].resize(recv_count_[k] * records::kMotionSize);
    std::vector<MPI_Request> req(2 * neighbours_.size());
    for (std::size_t k = 0; k < neighbours_.size(); ++k) {
      times_.ghost_bytes += static_cast<double>(send_buf_[k].size() * sizeof(double));
      MPI_Irecv(recv_buf_[k].data(), as_int(recv_buf_[k].size()), MPI_DOUBLE, neighbours_[k], kMotionTag, comm_, &req[2 * k]);
      MPI_Isend(send_buf_[k].data(), as_int(send_buf_[k].size()), MPI_DOUBLE, neighbours_[k], kMotionTag, comm_, &req[2 * k + 1]);
    }
    MPI_Waitall(static_cast<int>(req.size()), req.data(), MPI_STATUSES_IGNORE);
    std::size_t g = p.n_local();
    for (std::size_t k = 0; k < neighbours_.size(); ++k)
      for (std::size_t j = 0; j < recv_count_[k]; ++j) records::unpack_motion(&recv_buf_[k][j * records::kMotionSize], p, g++);
  }

  void barrier() override { MPI_Barrier(comm_); }

  bool any(bool local) override {
    const Timed timed(times_.reductions);
    int in = local ? 1 : 0, out = 0;
    MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_LOR, comm_);
    return out != 0;
  }

  unsigned flags(unsigned local) override {
    const Timed timed(times_.reductions);
    unsigned out = 0;
    MPI_Allreduce(&local, &out, 1, MPI_UNSIGNED, MPI_BOR, comm_);
    return out;
  }

  std::string first_failure(const std::string& local) override {
    const Timed timed(times_.reductions);
    const int n = as_int(local.size());
    std::vector<int> sizes(static_cast<std::size_t>(ranks_));
    MPI_Allgather(&n, 1, MPI_INT, sizes.data(), 1, MPI_INT, comm_);
    int from = -1;
    for (int r = 0; r < ranks_ && from < 0; ++r)
      if (sizes[static_cast<std::size_t>(r)] > 0) from = r;
    if (from < 0) return {};
    std::string message(static_cast<std::size_t>(sizes[static_cast<std::size_t>(from)]), '\0');
    if (rank_ == from) message = local;
    MPI_Bcast(message.data(), as_int(message.size()), MPI_CHAR, from, comm_);
    return message;
  }

  double max(double local) override {
    const Timed timed(times_.reductions);
    double out = 0.0;
    MPI_Allreduce(&local, &out, 1, MPI_DOUBLE, MPI_MAX, comm_);
    return out;
  }

  double sum(double local) override {
    const Timed timed(times_.reductions);
    std::vector<double> all(static_cast<std::size_t>(ranks_));
    MPI_Allgather(&local, 1, MPI_DOUBLE, all.data(), 1, MPI_DOUBLE, comm_);
    double s = 0.0;
    for (const double v : all) s += v;
    return s;
  }

  ParticleStore gather(const ParticleStore& p) override {
    const Timed timed(times_.gathers);
    const std::size_t slots = p.wall_shear.size();
    std::vector<double> mine;
    mine.reserve(p.n_local() * records::grain_size(slots));
    for (std::size_t i = 0; i < p.n_local(); ++i) records::pack_grain(p, i, mine);
    const std::vector<double> all = allgather(mine);
    ParticleStore flat;
    flat.wall_shear.assign(slots, {});
    records::unpack_grains(all.data(), all.size() / records::grain_size(slots), slots, flat);
    return records::by_id(flat);
  }

  std::vector<HistoryEntry> gather(const std::vector<HistoryEntry>& local) override {
    const Timed timed(times_.gathers);
    std::vector<double> mine;
    mine.reserve(local.size() * records::kHistorySize);
    for (const HistoryEntry& e : local) records::pack_history(e, mine);
    const std::vector<double> all = allgather(mine);
    std::vector<HistoryEntry> out;
    out.reserve(all.size() / records::kHistorySize);
    for (std::size_t k = 0; k < all.size(); k += records::kHistorySize) out.push_back(records::unpack_history(&all[k]));
    records::sort_unique(out);
    return out;
  }

  DomainTimes times() const override { return times_; }

 private:
  static constexpr int kMotionTag = 11, kGhostTag = 12;

  // Every process's `mine`, concatenated in rank order, on every process.
  std::vector<double> allgather(const std::vector<double>& mine) {
    const int n = as_int(mine.size());
    std::vector<int> counts(static_cast<std::size_t>(ranks_)), offsets(static_cast<std::size_t>(ranks_), 0);
    MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, comm_);
    std::size_t total = 0;
    for (int r = 0; r < ranks_; ++r) {
      offsets[static_cast<std::size_t>(r)] = as_int(total);
      total += static_cast<std::size_t>(counts[static_cast<std::size_t>(r)]);
    }
    std::vector<double> all(total);
    MPI_Allgatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, comm_);
    return all;
  }

  // out[r] to rank r, for every r; returns what each rank sent here.
  std::vector<std::vector<double>> alltoall(const std::vector<std::vector<double>>& out) {
    const auto n = static_cast<std::size_t>(ranks_);
    std::vector<int> send_counts(n), recv_counts(n), send_offsets(n, 0), recv_offsets(n, 0);
    std::vector<double> send;
    for (std::size_t r = 0; r < n; ++r) {
      send_offsets[r] = as_int(send.size());
      send_counts[r] = as_int(out[r].size());
      send.insert(send.end(), out[r].begin(), out[r].end());
    }
    MPI_Alltoall(send_counts.data(), 1, MPI_INT, recv_counts.data(), 1, MPI_INT, comm_);
    std::size_t total = 0;
    for (std::size_t r = 0; r < n; ++r) {
      recv_offsets[r] = as_int(total);
      total += static_cast<std::size_t>(recv_counts[r]);
    }
    std::vector<double> recv(total);
    MPI_Alltoallv(send.data(), send_counts.data(), send_offsets.data(), MPI_DOUBLE, recv.data(), recv_counts.data(),
                  recv_offsets.data(), MPI_DOUBLE, comm_);
    std::vector<std::vector<double>> in(n);
    for (std::size_t r = 0; r < n; ++r)
      in[r].assign(recv.begin() + recv_offsets[r], recv.begin() + recv_offsets[r] + recv_counts[r]);
    return in;
  }

  // out[k] to neighbours_[k]; returns what each neighbour sent here (the relation is symmetric).
  std::vector<std::vector<double>> exchange(const std::vector<std::vector<double>>& out) {
    const std::size_t n = neighbours_.size();
    std::vector<int> send_counts(n), recv_counts(n);
    std::vector<MPI_Request> req(2 * n);
    for (std::size_t k = 0; k < n; ++k) {
      send_counts[k] = as_int(out[k].size());
      MPI_Irecv(&recv_counts[k], 1, MPI_INT, neighbours_[k], kGhostTag, comm_, &req[2 * k]);
      MPI_Isend(&send_counts[k], 1, MPI_INT, neighbours_[k], kGhostTag, comm_, &req[2 * k + 1]);
    }
    MPI_Waitall(static_cast<int>(req.size()), req.data(), MPI_STATUSES_IGNORE);
    std::vector<std::vector<double>> in(n);
    for (std::size_t k = 0; k < n; ++k) {
      in[k].resize(static_cast<std::size_t>(recv_counts[k]));
      MPI_Irecv(in[k].data(), recv_counts[k], MPI_DOUBLE, neighbours_[k], kGhostTag, comm_, &req[2 * k]);
      MPI_Isend(out[k].data(), send_counts[k], MPI_DOUBLE, neighbours_[k], kGhostTag, comm_, &req[2 * k + 1]);
    }
    MPI_Waitall(static_cast<int>(req.size()), req.data(), MPI_STATUSES_IGNORE);
    return in;
  }

  MPI_Comm comm_;
  int rank_ = 0, ranks_ = 1;
  Bisection cuts_;
  std::vector<int> neighbours_;                       // ranks whose subdomain is within reach, ascending
  std::vector<std::vector<std::uint32_t>> send_;      // per neighbour: the local grains it holds as ghosts
  std::vector<std::size_t> recv_count_;               // per neighbour: the ghosts it sends here
  std::vector<std::vector<double>> send_buf_, recv_buf_;
  DomainTimes times_;
};

}  // namespace

std::unique_ptr<Domain> make_world_domain() { return std::make_unique<WorldDomain>(); }

}  // namespace dem::mpi
