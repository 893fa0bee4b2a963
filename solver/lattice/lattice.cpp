#include "lattice/lattice.hpp"

#include "lattice/d3q19.hpp"

namespace slurry {
using namespace d3q19;

Lattice::Lattice(LatticeGrid grid, double tau, double trt_magic) : grid_(grid), tau_plus_(tau) {
  omega_plus_ = 1.0 / tau;
  const double tau_minus = 0.5 + trt_magic / (tau - 0.5);  // Lambda = (tau+ - 1/2)(tau- - 1/2)
  omega_minus_ = 1.0 / tau_minus;
  const auto n = grid_.n();
  f_[0].assign(Q * n, 0.0);
  f_[1].assign(Q * n, 0.0);
  rho_.assign(n, 1.0);
  ux_.assign(n, 0.0);
  uy_.assign(n, 0.0);
  uz_.assign(n, 0.0);
  initialise(1.0, 0, 0, 0);
}

static inline double equilibrium(int q, double rho, double ux, double uy, double uz, double usq) {
  const double cu = cx[q] * ux + cy[q] * uy + cz[q] * uz;
  return w[q] * rho * (1.0 + 3.0 * cu + 4.5 * cu * cu - 1.5 * usq);
}

void Lattice::initialise(double rho0, double u0x, double u0y, double u0z) {
  const auto n = grid_.n();
  std::vector<double> r(n, rho0), a(n, u0x), b(n, u0y), c(n, u0z);
  initialise_fields(r, a, b, c);
}

void Lattice::initialise_fields(const std::vector<double>& rho, const std::vector<double>& ux,
                                const std::vector<double>& uy, const std::vector<double>& uz) {
  const auto n = grid_.n();
  rho_ = rho, ux_ = ux, uy_ = uy, uz_ = uz;
  for (std::int64_t i = 0; i < n; ++i) {
    const double usq = ux[i] * ux[i] + uy[i] * uy[i] + uz[i] * uz[i];
    for (int q = 0; q < Q; ++q) f_[cur_][q * n + i] = equilibrium(q, rho[i], ux[i], uy[i], uz[i], usq);
  }
}

// Offsets of the source rows of (y, z) for every direction (pull streaming, periodic).
static inline void source_rows(int y, int z, int nx, int ny, int nz, std::int64_t row_src[Q]) {
  for (int q = 0; q < Q; ++q)
    row_src[q] = std::int64_t(nx) * ((y - cy[q] + ny) % ny + std::int64_t(ny) * ((z - cz[q] + nz) % nz));
}

// Pulls the 19 populations streaming into cell x of a row; returns their density and momentum.
static inline void pull(const double* __restrict src, std::int64_t n, const std::int64_t row_src[Q], int x, int nx,
                        double f[Q], double& r0, double& jx, double& jy, double& jz) {
  r0 = jx = jy = jz = 0;
  for (int q = 0; q < Q; ++q) {
    int xs = x - cx[q];
    xs = xs < 0 ? xs + nx : (xs >= nx ? xs - nx : xs);
    f[q] = src[q * n + row_src[q] + xs];
    r0 += f[q];
    jx += cx[q] * f[q];
    jy += cy[q] * f[q];
    jz += cz[q] * f[q];
  }
}

void Lattice::bare_velocity(std::vector<double>& vx, std::vector<double>& vy, std::vector<double>& vz) const {
  const int nx = grid_.nx, ny = grid_.ny, nz = grid_.nz;
  const std::int64_t n = grid_.n();
  vx.resize(n), vy.resize(n), vz.resize(n);
  const double* __restrict src = f_[cur_].data();
#pragma omp parallel for schedule(static)
  for (int z = 0; z < nz; ++z) {
    double f[Q];
    for (int y = 0; y < ny; ++y) {
      std::int64_t row_src[Q];
      source_rows(y, z, nx, ny, nz, row_src);
      const std::int64_t row = std::int64_t(nx) * (y + std::int64_t(ny) * z);
      for (int x = 0; x < nx; ++x) {
        double r0, jx, jy, jz;
        pull(src, n, row_src, x, nx, f, r0, jx, jy, jz);
        const double inv = 1.0 / r0;
        vx[row + x] = jx * inv, vy[row + x] = jy * inv, vz[row + x] = jz * inv;
      }
    }
  }
}

void Lattice::step(const LatticeSources& s) {
  const int nx = grid_.nx, ny = grid_.ny, nz = grid_.nz;
  const std::int64_t n = grid_.n();
  const double* __restrict src = f_[cur_].data();
  double* __restrict dst = f_[1 - cur_].data();
  const double op = omega_plus_, om = omega_minus_;
  const double kp = 1.0 - 0.5 * op, km = 1.0 - 0.5 * om;  // Guo half-step factors per TRT mode
  const double* phic = s.liquid_fraction;
  const double* phic_prev = s.liquid_fraction_prev;
  const bool field_force = s.force_x != nullptr;

#pragma omp parallel for schedule(static)
  for (int z = 0; z < nz; ++z) {
    double f[Q], feq[Q];
    for (int y = 0; y < ny; ++y) {
      std::int64_t row_src[Q];
      source_rows(y, z, nx, ny, nz, row_src);
      const std::int64_t row = std::int64_t(nx) * (y + std::int64_t(ny) * z);
      for (int x = 0; x < nx; ++x) {
        const std::int64_t i = row + x;
        double r0, jx, jy, jz;
        pull(src, n, row_src, x, nx, f, r0, jx, jy, jz);
        double Fx = s.body_force[0], Fy = s.body_force[1], Fz = s.body_force[2];
        if (field_force) Fx += s.force_x[i], Fy += s.force_y[i], Fz += s.force_z[i];
        const double inv = 1.0 / r0;
        const double ux = (jx + 0.5 * Fx) * inv, uy = (jy + 0.5 * Fy) * inv, uz = (jz + 0.5 * Fz) * inv;
        double S = 0.0;  // mass source of eq. 3 per time step: -(rho/phi_c)(d phi_c/dt + u . grad phi_c)
        if (phic) {
          const int xm = x == 0 ? nx - 1 : x - 1, xp = x == nx - 1 ? 0 : x + 1;
          const int ym = y == 0 ? ny - 1 : y - 1, yp = y == ny - 1 ? 0 : y + 1;
          const int zm = z == 0 ? nz - 1 : z - 1, zp = z == nz - 1 ? 0 : z + 1;
          const double gx = 0.5 * (phic[row + xp] - phic[row + xm]);
          const double gy = 0.5 * (phic[grid_.index(x, yp, z)] - phic[grid_.index(x, ym, z)]);
          const double gz = 0.5 * (phic[grid_.index(x, y, zp)] - phic[grid_.index(x, y, zm)]);
          const double dt = phic[i] - phic_prev[i];
          S = -(r0 / phic[i]) * (dt + ux * gx + uy * gy + uz * gz);
        }
        const double rho = r0 + 0.5 * S;
        const double usq = ux * ux + uy * uy + uz * uz;
        const double uF = ux * Fx + uy * Fy + uz * Fz;
        for (int q = 0; q < Q; ++q) feq[q] = equilibrium(q, rho, ux, uy, uz, usq);
        for (int q = 0; q < Q; ++q) {
          const int qb = opposite[q];
          const double fp = 0.5 * (f[q] + f[qb]), fm = 0.5 * (f[q] - f[qb]);
          const double ep = 0.5 * (feq[q] + feq[qb]), em = 0.5 * (feq[q] - feq[qb]);
          const double cu = cx[q] * ux + cy[q] * uy + cz[q] * uz;
          const double cF = cx[q] * Fx + cy[q] * Fy + cz[q] * Fz;
          // Guo forcing split into its even and odd parts, plus the mass source w_q S (1 + c.u/cs^2)
          const double src_even = w[q] * (9.0 * cu * cF - 3.0 * uF + S);
          const double src_odd = w[q] * (3.0 * cF + 3.0 * S * cu);
          dst[q * n + i] = f[q] - op * (fp - ep) - om * (fm - em) + kp * src_even + km * src_odd;
        }
        rho_[i] = rho;
        ux_[i] = ux;
        uy_[i] = uy;
        uz_[i] = uz;
      }
    }
  }
  cur_ = 1 - cur_;
}

}  // namespace slurry
