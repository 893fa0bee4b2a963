// The coupled implicit lubrication of lubrication.hpp: conjugate gradients on the pair system.
#include "particles/lubrication.hpp"

#include <cmath>

#include <omp.h>

namespace slurry {

namespace {
constexpr int kBlock = 256;  // pairs per partial sum of a dot product: fixed, so any thread count gives the same bytes
// Below this many lubricated pairs the solve runs on one thread: a CG iteration has 6 barriers
// (~100 a step), which cost more than they save on small systems, and far more where the threads
// share their cores with other work (ctest -j2 with 2 threads per test: a corner of the stability
// test took 20 ms a step). The base-case box has ~4800; its box x 8 ~38,000.
constexpr int kParallelPairs = 20000;

// phi(g) = (1 - e^-g)/g, and the pair's 1/beta = phi/(1 - phi) and gamma/beta = (phi - e^-g)/(1 - phi)
// (lubrication.hpp). Below g = 1e-4 the differences cancel: their Taylor series, to g^2 (error ~g^3).
void pair_factors(double g, double& inv_beta, double& gamma_over_beta) {
  if (g < 1e-4) {
    const double one_minus_phi = g / 2 - g * g / 6, phi_minus_e = g / 2 - g * g / 3;
    inv_beta = (1.0 - one_minus_phi) / one_minus_phi;
    gamma_over_beta = phi_minus_e / one_minus_phi;
    return;
  }
  const double e = std::exp(-g), phi = -std::expm1(-g) / g;
  inv_beta = phi / (1.0 - phi);
  gamma_over_beta = (phi - e) / (1.0 - phi);
}

// Sum over blocks in block order of the blocks' own sums (in index order): fixed, thread-independent.
double blocked_sum(const std::vector<double>& partial) {
  double s = 0.0;
  for (double v : partial) s += v;
  return s;
}
}  // namespace

std::size_t Lubrication::bytes() const {
  const Work& w = work_;
  std::size_t b = 0;
  for (const auto* v : {&w.inv_beta, &w.rhs, &w.x, &w.r, &w.z, &w.d, &w.Ad, &w.ux, &w.uy, &w.uz, &w.partial,
                        &w.partial_b, &w.nx, &w.ny, &w.nz, &w.csign})
    b += v->capacity() * sizeof(double);
  for (const auto* v : {&w.lub, &w.involved, &w.pos, &w.end_i, &w.end_j, &w.cstart, &w.centry, &w.cfill})
    b += v->capacity() * sizeof(int);
  return b;
}

void Lubrication::operator()(Particles& p, const std::vector<Pair>& pairs, double dt) const {
  const std::vector<double> u0x = p.ux, u0y = p.uy, u0z = p.uz;
  (*this)(p, pairs, dt, u0x, u0y, u0z);
}

void Lubrication::operator()(Particles& p, const std::vector<Pair>& pairs, double dt, const std::vector<double>& u0x,
                             const std::vector<double>& u0y, const std::vector<double>& u0z) const {
  // every pair with a finite distance is a candidate (a search lists those beyond the cut-off with dist = inf)
  std::vector<int> act;
  act.reserve(pairs.size());
  for (std::size_t e = 0; e < pairs.size(); ++e)
    if (std::isfinite(pairs[e].dist)) act.push_back(int(e));
  // u0 may alias p's velocities (the overload above copies them): solve reads u0 before it writes p
  solve(p, pairs, act.data(), act.size(), dt, u0x, u0y, u0z);
}

void Lubrication::operator()(Particles& p, const NeighbourSearch& ns, double dt, const std::vector<double>& u0x,
                             const std::vector<double>& u0y, const std::vector<double>& u0z) const {
  solve(p, ns.pairs(), ns.active_pairs(), ns.active_pair_count(), dt, u0x, u0y, u0z);
}

void Lubrication::solve(Particles& p, const std::vector<Pair>& pairs, const int* act, std::size_t n_act, double dt, const std::vector<double>& u0x,
                        const std::vector<double>& u0y, const std::vector<double>& u0z) const {
  Work& w = work_;
  const double d = p.diameter, m = p.mass;
  w.stats = Stats{};
  // 1. The lubricated pairs (gap below d/10), in pair order, their factors and the right-hand side.
  w.lub.clear();
  for (std::size_t k = 0; k < n_act; ++k) {
    const int e = act[k];
    if (coefficient(pairs[e].dist - d, d) > 0.0) w.lub.push_back(e);
  }
  const int P = static_cast<int>(w.lub.size());
  w.stats.pairs = P;
  if (P == 0) return;
  for (auto* v : {&w.inv_beta, &w.rhs, &w.x, &w.r, &w.z, &w.d, &w.Ad}) v->assign(P, 0.0);
  // involved particles in index order, and each one's slot (pos; -1 for the others)
  w.pos.assign(p.size(), -1);
  for (int k = 0; k < P; ++k) w.pos[pairs[w.lub[k]].i] = w.pos[pairs[w.lub[k]].j] = 0;
  w.involved.clear();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (w.pos[i] == 0) w.pos[i] = int(w.involved.size()), w.involved.push_back(int(i));
  const int M = static_cast<int>(w.involved.size());
  w.ux.assign(M, 0.0), w.uy.assign(M, 0.0), w.uz.assign(M, 0.0);
  const int B = (P + kBlock - 1) / kBlock;
  w.partial.assign(B, 0.0);
  // Compact copies: the pairs' normals and ends, and per involved particle its lubricated pairs in
  // pair order (CSR: the pair's index, and +1 where the particle is j, -1 where it is i, as a
  // factor: a branch on the sign would be mispredicted half the time).
  w.nx.resize(P), w.ny.resize(P), w.nz.resize(P), w.end_i.resize(P), w.end_j.resize(P);
  w.cstart.assign(M + 1, 0);
  for (int k = 0; k < P; ++k) {
    const Pair& c = pairs[w.lub[k]];
    w.nx[k] = c.nx, w.ny[k] = c.ny, w.nz[k] = c.nz;
    w.end_i[k] = w.pos[c.i], w.end_j[k] = w.pos[c.j];
    ++w.cstart[w.end_i[k] + 1], ++w.cstart[w.end_j[k] + 1];
  }
  for (int a = 0; a < M; ++a) w.cstart[a + 1] += w.cstart[a];
  w.centry.resize(2 * std::size_t(P)), w.csign.resize(2 * std::size_t(P));
  w.cfill.assign(w.cstart.begin(), w.cstart.end() - 1);
  for (int k = 0; k < P; ++k) {
    const int a = w.cfill[w.end_i[k]]++, b = w.cfill[w.end_j[k]]++;
    w.centry[a] = k, w.csign[a] = -1.0, w.centry[b] = k, w.csign[b] = 1.0;
  }
  const int* const end_i = w.end_i.data();
  const int* const end_j = w.end_j.data();
  const int* const cstart = w.cstart.data();
  const int* const centry = w.centry.data();
  const double* const csign = w.csign.data();
  const double *const nx = w.nx.data(), *const ny = w.ny.data(), *const nz = w.nz.data();
  double *const Ux = w.ux.data(), *const Uy = w.uy.data(), *const Uz = w.uz.data();

  // v (per lubricated pair) -> B^T v per involved particle (+v n on j, -v n on i), in pair order.
  auto scatter = [&](const double* v) {
#pragma omp for schedule(static)
    for (int a = 0; a < M; ++a) {
      double sx = 0, sy = 0, sz = 0;
      for (int q = cstart[a]; q < cstart[a + 1]; ++q) {
        const int k = centry[q];
        const double s = csign[q] * v[k];
        sx += s * nx[k], sy += s * ny[k], sz += s * nz[k];
      }
      Ux[a] = sx, Uy[a] = sy, Uz[a] = sz;
    }
  };

  double rz = 0, b_norm = 0, alpha = 0, beta_cg = 0;
  bool done = false;
  const double tol = tolerance;
  const int max_it = max_iterations;
  double* const x = w.x.data();
  double* const r = w.r.data();
  double* const z = w.z.data();
  double* const dv = w.d.data();
  double* const Ad = w.Ad.data();
  const double* const ib = w.inv_beta.data();
  double* const part = w.partial.data();
  w.partial_b.assign(B, 0.0);
  double* const part_b = w.partial_b.data();
#pragma omp parallel if (P >= kParallelPairs)
  {
    // right-hand side -(r1 + gamma/beta r0) and the diagonal 1/beta (+1 from K)
#pragma omp for schedule(static)
    for (int k = 0; k < P; ++k) {
      const Pair& c = pairs[w.lub[k]];
      const double g = 2.0 * coefficient(c.dist - d, d) * dt / m;
      double gb;
      pair_factors(g, w.inv_beta[k], gb);
      const double r1 = (p.ux[c.j] - p.ux[c.i]) * c.nx + (p.uy[c.j] - p.uy[c.i]) * c.ny + (p.uz[c.j] - p.uz[c.i]) * c.nz;
      const double r0 = (u0x[c.j] - u0x[c.i]) * c.nx + (u0y[c.j] - u0y[c.i]) * c.ny + (u0z[c.j] - u0z[c.i]) * c.nz;
      w.rhs[k] = -(r1 + gb * r0);
    }
    // preconditioned CG from x = 0: r = b, z = r / diag, d = z
#pragma omp for schedule(static)
    for (int b = 0; b < B; ++b) {
      double s = 0, t = 0;
      for (int k = b * kBlock; k < std::min(P, (b + 1) * kBlock); ++k) {
        x[k] = 0.0, r[k] = w.rhs[k], z[k] = r[k] / (ib[k] + 1.0), dv[k] = z[k];
        s += r[k] * z[k], t += r[k] * r[k];
      }
      part[b] = s, part_b[b] = t;
    }
#pragma omp single
    {
      rz = blocked_sum(w.partial), b_norm = std::sqrt(blocked_sum(w.partial_b));
      done = !(b_norm > 0.0);  // nothing to damp (or a NaN: left to the scene's guards)
    }
    for (int it = 0; it < max_it && !done; ++it) {  // every thread sees the same done (set before a barrier)
      scatter(dv);
      // A d = d / beta + K d, and the partial sums of d . A d
#pragma omp for schedule(static)
      for (int b = 0; b < B; ++b) {
        double s = 0;
        for (int k = b * kBlock; k < std::min(P, (b + 1) * kBlock); ++k) {
          const int a = end_i[k], e = end_j[k];
          const double Kd = 0.5 * ((Ux[e] - Ux[a]) * nx[k] + (Uy[e] - Uy[a]) * ny[k] + (Uz[e] - Uz[a]) * nz[k]);
          Ad[k] = ib[k] * dv[k] + Kd;
          s += dv[k] * Ad[k];
        }
        part[b] = s;
      }
#pragma omp single
      alpha = rz / blocked_sum(w.partial);
#pragma omp for schedule(static)
      for (int b = 0; b < B; ++b) {
        double s = 0, t = 0;
        for (int k = b * kBlock; k < std::min(P, (b + 1) * kBlock); ++k) {
          x[k] += alpha * dv[k], r[k] -= alpha * Ad[k], z[k] = r[k] / (ib[k] + 1.0);
          s += r[k] * z[k], t += r[k] * r[k];
        }
        part[b] = s, part_b[b] = t;
      }
#pragma omp single
      {
        const double rz_new = blocked_sum(w.partial), res = std::sqrt(blocked_sum(w.partial_b)) / b_norm;
        w.stats.iterations = it + 1, w.stats.residual = res;
        done = !(res > tol);  // converged (or NaN: stop, the scene's guards report it)
        beta_cg = rz_new / rz, rz = rz_new;
      }
      if (!done) {
#pragma omp for schedule(static)
        for (int k = 0; k < P; ++k) dv[k] = z[k] + beta_cg * dv[k];
      }
    }
    // u = u1 + B^T lambda / 2
    scatter(x);
#pragma omp for schedule(static)
    for (int a = 0; a < M; ++a) {
      const int i = w.involved[a];
      p.ux[i] += 0.5 * Ux[a], p.uy[i] += 0.5 * Uy[a], p.uz[i] += 0.5 * Uz[a];
    }
  }
}

}  // namespace slurry
