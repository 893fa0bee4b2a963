#include "particles/neighbour_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <omp.h>

#include "parallel/work_split.hpp"

namespace slurry {

namespace {
// Minimum image of a separation component by selects (the values of min_image, without its
// branches in the candidate loop). Odd in d: the search's emit() and refresh() rely on it to give
// the same bits whichever particle a pair was seen from.
inline double min_image_select(double d, double L, double h) { return d > h ? d - L : d < -h ? d + L : d; }
}  // namespace

// Cell list by counting sort (particles of a cell contiguous, in increasing index), and per cell
// the unique neighbour cells, computed once per box (boxes of 1 or 2 cells visit no cell twice).
const std::vector<Pair>& NeighbourSearch::find_pairs(const Particles& p) {
  const double radius = cutoff_ + skin_;
  ++searches_;
  if (skin_ > 0) ref_x_ = p.x, ref_y_ = p.y, ref_z_ = p.z;
  int nc[3];
  for (int a = 0; a < 3; ++a) nc[a] = std::max(1, static_cast<int>(std::floor(p.box[a] / radius)));
  const int ncell = nc[0] * nc[1] * nc[2];
  if (ncell != ncell_ || nc[0] != nc_[0] || nc[1] != nc_[1]) {
    ncell_ = ncell;
    for (int a = 0; a < 3; ++a) nc_[a] = nc[a];
    // boxes of at least 3 cells per side: the 13 forward neighbours (half shell); smaller boxes: every
    // unique neighbour cell, pairs kept once by index order
    half_shell_ = nc[0] >= 3 && nc[1] >= 3 && nc[2] >= 3;
    std::vector<int> off[3];
    for (int a = 0; a < 3; ++a)
      off[a] = nc[a] == 1 ? std::vector<int>{0} : nc[a] == 2 ? std::vector<int>{0, 1} : std::vector<int>{-1, 0, 1};
    neighbour_start_.assign(ncell + 1, 0);
    neighbour_cells_.clear();
    for (int cz = 0; cz < nc[2]; ++cz)
      for (int cy = 0; cy < nc[1]; ++cy)
        for (int cx = 0; cx < nc[0]; ++cx) {
          for (int oz : off[2])
            for (int oy : off[1])
              for (int ox : off[0]) {
                if (half_shell_) {  // forward: (oz, oy, ox) lexicographically after (0, 0, 0)
                  const bool forward = oz > 0 || (oz == 0 && (oy > 0 || (oy == 0 && ox > 0)));
                  if (!forward) continue;
                }
                neighbour_cells_.push_back((cx + ox + nc[0]) % nc[0] +
                                           nc[0] * ((cy + oy + nc[1]) % nc[1] + nc[1] * ((cz + oz + nc[2]) % nc[2])));
              }
          neighbour_start_[cx + nc[0] * (cy + nc[1] * cz) + 1] = static_cast<int>(neighbour_cells_.size());
        }
  }
  const int N = static_cast<int>(p.size());
  cell_of_.resize(N);
  cell_start_.assign(ncell + 1, 0);
  const double sx = nc[0] / p.box[0], sy = nc[1] / p.box[1], sz = nc[2] / p.box[2];
  const double c2 = radius * radius, cut2 = cutoff_ * cutoff_;
  // with a skin, coincident centres are listed too (inactive): they may part before the next search
  const bool keep_coincident = skin_ > 0;
  const double Lx = p.box[0], Ly = p.box[1], Lz = p.box[2];
  xs_.resize(N), ys_.resize(N), zs_.resize(N);
  sorted_.resize(N);
  const int T = omp_get_max_threads();
  active_count_.resize(T + 1, 1);
  if (int(buffers_.size()) < T) buffers_.resize(T);
  ThreadBuffers* buffers = buffers_.data();
  // One parallel region: binning (serial, a counting sort keeps each cell in increasing index), then
  // the pair search over contiguous ranges of cells of about equal particle counts, each thread into
  // its own buffer, concatenated in range order: the list is the same for every thread count.
#pragma omp parallel
  {
#pragma omp for schedule(static)
    for (int i = 0; i < N; ++i) {
      const int cx = std::min(nc[0] - 1, static_cast<int>(p.x[i] * sx));
      const int cy = std::min(nc[1] - 1, static_cast<int>(p.y[i] * sy));
      const int cz = std::min(nc[2] - 1, static_cast<int>(p.z[i] * sz));
      cell_of_[i] = cx + nc[0] * (cy + nc[1] * cz);
    }
#pragma omp single
    {
      for (int i = 0; i < N; ++i) ++cell_start_[cell_of_[i] + 1];
      for (int c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
      fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
      for (int i = 0; i < N; ++i) sorted_[fill_[cell_of_[i]]++] = i;
    }
    // positions in cell order: the inner loop reads contiguous memory
#pragma omp for schedule(static)
    for (int a = 0; a < N; ++a) xs_[a] = p.x[sorted_[a]], ys_[a] = p.y[sorted_[a]], zs_[a] = p.z[sorted_[a]];
    const int nth = omp_get_num_threads(), t = omp_get_thread_num();
    // cells [c0, c1): from the cell holding the first particle of this thread's share (WorkSplit) to the next one's
    auto first_cell = [&](int t) {
      if (t >= nth) return ncell;
      const int target = int(WorkSplit::instance().begin(t, nth, N));  // the thread's share of particles
      return int(std::upper_bound(cell_start_.begin(), cell_start_.end(), target) - cell_start_.begin()) - 1;
    };
    const int c0 = t == 0 ? 0 : first_cell(t), c1 = first_cell(t + 1);
    std::vector<Pair>& out = buffers[t].pairs;
    out.clear();
    const int* __restrict srt = sorted_.data();
    const double* __restrict xs = xs_.data();
    const double* __restrict ys = ys_.data();
    const double* __restrict zs = zs_.data();
    const int* __restrict cs = cell_start_.data();
    const double hx = 0.5 * Lx, hy = 0.5 * Ly, hz = 0.5 * Lz;
    // Candidates b of particle a in [b0, b1) within the cut-off are appended to hits, branch-free
    // (minimum image by selects, the same values as min_image); emit() then writes the pairs of a in
    // candidate order. Keeps the unpredictable hit test out of the candidate loop.
    std::vector<int>& hits = buffers[t].hits;
    int n_hits = 0;
    auto separation = [&](int a, int b, double& dx, double& dy, double& dz) {
      dx = xs[b] - xs[a], dy = ys[b] - ys[a], dz = zs[b] - zs[a];
      dx = min_image_select(dx, Lx, hx), dy = min_image_select(dy, Ly, hy), dz = min_image_select(dz, Lz, hz);
      return dx * dx + dy * dy + dz * dz;
    };
    auto scan = [&](int a, int b0, int b1) {
      if (std::size_t(n_hits + b1 - b0) > hits.size()) hits.resize(2 * std::size_t(n_hits + b1 - b0));
      int* __restrict h = hits.data() + n_hits;
      int m = 0;
      for (int b = b0; b < b1; ++b) {
        double dx, dy, dz;
        const double r2 = separation(a, b, dx, dy, dz);
        h[m] = b;
        m += (r2 < c2) & ((r2 != 0.0) | keep_coincident);
      }
      n_hits += m;
    };
    auto emit = [&](int a) {
      for (int q = 0; q < n_hits; ++q) {
        const int b = hits[q];
        double dx, dy, dz;
        const double r2 = separation(a, b, dx, dy, dz);
        const int i = srt[a], j = srt[b];
        if (!(r2 < cut2) || r2 == 0.0) {  // in the skin (or coincident): listed, no force yet
          out.push_back({std::min(i, j), std::max(i, j), 0.0, 0.0, 0.0, std::numeric_limits<double>::infinity()});
          continue;
        }
        const double r = std::sqrt(r2);
        // n from the lower index to the higher, computed in that direction (as refresh() does; the
        // negated separation would differ from it in the sign of a zero component)
        if (i > j) separation(b, a, dx, dy, dz);
        out.push_back({std::min(i, j), std::max(i, j), dx / r, dy / r, dz / r, r});
      }
      n_hits = 0;
    };
    auto check = [&](int a, int b) { scan(a, b, b + 1), emit(a); };
    if (half_shell_) {
      // each pair once: same cell with b > a, and the 13 forward neighbour cells, in the order of
      // neighbour_cells_: (0,0,+1), then rows (0,+1,-1..+1), (+1,-1,-1..+1), (+1,0,..), (+1,+1,..).
      // Cells adjacent in x are adjacent in the sorted array (unless the row wraps), so a row of
      // three cells is one contiguous range: the same b in the same order, fewer loop starts.
      for (int c = c0; c < c1; ++c) {
        const int* nb = &neighbour_cells_[neighbour_start_[c]];
        for (int a = cs[c]; a < cs[c + 1]; ++a) {
          if (nb[0] == c + 1) scan(a, a + 1, cs[c + 2]);
          else scan(a, a + 1, cs[c + 1]), scan(a, cs[nb[0]], cs[nb[0] + 1]);
          for (int m = 0; m < 4; ++m) {
            const int l = nb[1 + 3 * m], r = nb[3 + 3 * m];
            if (r == l + 2) scan(a, cs[l], cs[r + 1]);
            else
              for (int q = 1 + 3 * m; q <= 3 + 3 * m; ++q) scan(a, cs[nb[q]], cs[nb[q] + 1]);
          }
          emit(a);
        }
      }
    } else {
      for (int c = c0; c < c1; ++c)
        for (int a = cs[c]; a < cs[c + 1]; ++a)
          for (int nb = neighbour_start_[c]; nb < neighbour_start_[c + 1]; ++nb) {
            const int d = neighbour_cells_[nb];
            for (int b = cs[d]; b < cs[d + 1]; ++b)
              if (srt[b] > srt[a]) check(a, b);
          }
    }
#pragma omp barrier
#pragma omp single
    {
      offsets_.assign(nth + 1, 0);
      for (int u = 0; u < nth; ++u) offsets_[u + 1] = offsets_[u] + buffers[u].pairs.size();
      pairs_.resize(offsets_[nth]);
    }
    std::copy(out.begin(), out.end(), pairs_.begin() + offsets_[t]);
    build_incidence(N, out);
    std::int64_t e0, e1, m = 0;  // this thread's share of the list for index_active (WorkSplit)
    my_range(std::int64_t(pairs_.size()), e0, e1);
#pragma omp barrier
    for (std::int64_t e = e0; e < e1; ++e) m += std::isfinite(pairs_[e].dist);
    index_active(e0, e1, m);
  }
  return pairs_;
}

const std::vector<Pair>& NeighbourSearch::update(const Particles& p, bool search) {
  ++updates_;
  // no list yet (ref_x_ empty), or one of another particle count: a search
  if (search || skin_ <= 0 || ref_x_.size() != p.size() || moved_past_half_skin(p)) return find_pairs(p);
  refresh(p);
  return pairs_;
}

void NeighbourSearch::restore(const Particles& p, const std::vector<double>& x, const std::vector<double>& y,
                              const std::vector<double>& z) {
  Particles at_search;  // find_pairs reads the box and the positions only
  for (int a = 0; a < 3; ++a) at_search.box[a] = p.box[a];
  at_search.x = x, at_search.y = y, at_search.z = z;
  find_pairs(at_search);
  refresh(p);
}

bool NeighbourSearch::moved_past_half_skin(const Particles& p) const {
  const double limit = 0.49 * skin_, limit2 = limit * limit;
  const int N = static_cast<int>(p.size());
  double worst = 0;  // a max: the same for any split
#pragma omp parallel for schedule(static) reduction(max : worst)
  for (int i = 0; i < N; ++i) {
    const double dx = min_image(p.x[i] - ref_x_[i], p.box[0]), dy = min_image(p.y[i] - ref_y_[i], p.box[1]);
    const double dz = min_image(p.z[i] - ref_z_[i], p.box[2]);
    worst = std::max(worst, dx * dx + dy * dy + dz * dz);
  }
  return worst > limit2;
}

// The arithmetic of the search's separation() and emit(), from i to j: min image by the same
// selects, which are odd in the separation, so i < j here gives the bits emit() gives for either
// scan order. Pairs a search at the cut-off would skip (r >= cut-off, and coincident centres) get
// dist = inf: no pair force acts at that distance, so the forces are those of such a search's pairs.
void NeighbourSearch::refresh(const Particles& p) {
  const double Lx = p.box[0], Ly = p.box[1], Lz = p.box[2], hx = 0.5 * Lx, hy = 0.5 * Ly, hz = 0.5 * Lz;
  const double c2 = cutoff_ * cutoff_;  // the search's test at skin 0
  const double* __restrict x = p.x.data();
  const double* __restrict y = p.y.data();
  const double* __restrict z = p.z.data();
  Pair* pairs = pairs_.data();  // not restrict: index_active() reads them through pairs_
  const std::int64_t n = static_cast<std::int64_t>(pairs_.size());
  active_count_.resize(omp_get_max_threads() + 1, 1);
#pragma omp parallel
  {
    std::int64_t e0, e1, m = 0;
    my_range(n, e0, e1);
    for (std::int64_t e = e0; e < e1; ++e) {
      Pair& c = pairs[e];
      double dx = x[c.j] - x[c.i], dy = y[c.j] - y[c.i], dz = z[c.j] - z[c.i];
      dx = min_image_select(dx, Lx, hx), dy = min_image_select(dy, Ly, hy), dz = min_image_select(dz, Lz, hz);
      const double r2 = dx * dx + dy * dy + dz * dz, r = std::sqrt(r2);
      // selects, not a branch (in or out of the cut-off is as good as random, pair by pair)
      const bool active = (r2 < c2) & (r2 != 0.0);  // what a search at the cut-off lists
      c.nx = active ? dx / r : 0.0, c.ny = active ? dy / r : 0.0, c.nz = active ? dz / r : 0.0;
      c.dist = active ? r : std::numeric_limits<double>::infinity();
      m += active;
    }
    index_active(e0, e1, m);
  }
}

// Each thread counted the active pairs of its share [e0, e1) of the list (WorkSplit); one thread
// turns the counts into offsets, then each writes its active indices (pair order within and across
// the shares).
// The parallel region's end is the barrier after it.
void NeighbourSearch::index_active(std::int64_t e0, std::int64_t e1, std::int64_t m) {
  const int T = omp_get_num_threads(), t = omp_get_thread_num();
  active_count_.row(t + 1)[0] = m;
#pragma omp barrier
#pragma omp single
  {
    active_count_.row(0)[0] = 0;
    for (int u = 0; u < T; ++u) active_count_.row(u + 1)[0] += active_count_.row(u)[0];
    n_active_ = static_cast<std::size_t>(active_count_.row(T)[0]);
    active_.resize(n_active_);
  }
  std::int64_t w = active_count_.row(t)[0];
  // Branch-free up to the share's last active pair: every index is written at w, and w moves on
  // past the active ones, so an inactive one's slot is taken by the next active pair of this share
  // (past that last one it would be the next share's first slot: written by the other thread).
  std::int64_t last = e1 - 1;
  while (last >= e0 && !std::isfinite(pairs_[last].dist)) --last;
  for (std::int64_t e = e0; e <= last; ++e) active_[w] = static_cast<int>(e), w += std::isfinite(pairs_[e].dist);
}

std::size_t NeighbourSearch::bytes() const {
  std::size_t b = pairs_.capacity() * sizeof(Pair) + offsets_.capacity() * sizeof(std::size_t);
  for (const auto& v : buffers_) b += v.pairs.capacity() * sizeof(Pair) + v.hits.capacity() * sizeof(int);
  for (const auto* v : {&neighbour_start_, &neighbour_cells_, &cell_of_, &cell_start_, &sorted_, &fill_, &incident_start_,
                         &incident_})
    b += v->capacity() * sizeof(int);
  b += incident_count_.bytes() + range_total_.bytes() + active_count_.bytes();
  b += active_.capacity() * sizeof(int);
  for (const auto* v : {&xs_, &ys_, &zs_, &ref_x_, &ref_y_, &ref_z_}) b += v->capacity() * sizeof(double);
  return b;
}

// Per particle, the pairs it belongs to, in pair order: a counting sort over the pair list, by every
// thread of the search's parallel region. Thread u counts the ends of its own pairs (own: its
// buffer, pairs()[offsets_[u] ..)) per particle; the thread that owns a particle (WorkSplit range,
// as in the contact sum) turns the counts into start positions, per particle the threads in order;
// then each thread writes the indices of its own pairs. Particle i's pairs from thread u come after
// those from threads before u and keep their order: pair order, as a serial sort gives. The lists of
// a thread's particles are written and later read (contacts) by that thread, mostly.
void NeighbourSearch::build_incidence(int N, const std::vector<Pair>& own) {
  const int T = omp_get_num_threads(), t = omp_get_thread_num();
#pragma omp single
  {
    incident_count_.resize(T, std::size_t(N));
    range_total_.resize(T + 1, 1);  // row u + 1: incidences of thread u's particles, then their prefix sum
    range_total_.row(0)[0] = 0;
    incident_start_.resize(N + 1);
  }
  int* cnt = incident_count_.row(t);
  std::fill(cnt, cnt + N, 0);
  for (const Pair& c : own) ++cnt[c.i], ++cnt[c.j];
#pragma omp barrier
  std::int64_t i0, i1;
  my_range(N, i0, i1);
  int total = 0;
  for (int i = int(i0); i < int(i1); ++i)
    for (int u = 0; u < T; ++u) total += incident_count_.row(u)[i];
  range_total_.row(t + 1)[0] = total;
#pragma omp barrier
#pragma omp single
  {
    for (int u = 0; u < T; ++u) range_total_.row(u + 1)[0] += range_total_.row(u)[0];
    incident_start_[N] = range_total_.row(T)[0];
    incident_.resize(incident_start_[N]);
  }
  int run = range_total_.row(t)[0];
  for (int i = int(i0); i < int(i1); ++i) {
    incident_start_[i] = run;
    for (int u = 0; u < T; ++u) {
      int& c = incident_count_.row(u)[i];
      const int n = c;
      c = run, run += n;
    }
  }
#pragma omp barrier
  int e = static_cast<int>(offsets_[t]);
  for (const Pair& c : own) incident_[cnt[c.i]++] = e, incident_[cnt[c.j]++] = e, ++e;
}

}  // namespace slurry
