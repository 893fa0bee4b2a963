// What one thread's share of a lattice step needs (Lattice::step), and the two builds of the row
// kernels that run it (lattice_rows.inc): the baseline's (AVX2) and AVX-512's, chosen per step
// parity when the lattice is built (Lattice::kernels()).
#pragma once
#include <cstdint>

#include "lattice/lattice.hpp"

namespace slurry {

struct Collision {
  double op, om, kp, km;  // TRT rates and the Guo half-step factors per mode
  double body[3];
  const double *fx, *fy, *fz;        // per-cell force, or null
  const double *phic, *phic_prev;    // phi_c now and before, or null
  double mass_correction;            // with phi_c: f_q += mass_correction w_q rho before the collision
  double *rho, *ux, *uy, *uz;        // macroscopic fields of the collision, from the row's start
  double* source;                    // with phi_c: the mass source S of each cell, from the row's start
  // Smagorinsky (Lattice::set_smagorinsky): 18 sqrt(2) C^2, the molecular tau+ and the TRT magic
  // parameter that fixes tau- per cell; smag18 = 0: off (the rates above hold for every cell).
  double smag18 = 0.0, tau0 = 1.0, magic = 0.1875;
};

namespace lattice_rows {

struct StepPlanes {
  LatticeGrid grid;
  std::int64_t stride;       // population_stride
  int parity;                // of the step (lattice.cpp, AA pattern)
  double* A;                 // populations (Lattice::pop())
  Collision c;               // rates, forces, fields; rho, u from the fields' start
  const LatticeSources* src;
  bool phi, field_force;     // with the mass source; with a per-cell force
  double *buffer, *ghost, *source;  // the thread's row buffer parts (null where absent)
  LatticeSums* plane_sums;   // per z plane
  // Walled axes (lattice/walls.hpp: plane 0 solid): grad phi_c of the mass source at the liquid cells
  // next to a wall reads the cell's own phi_c for the solid neighbour (the wall's mirror image).
  bool walled[3] = {false, false, false};
};

void planes_avx2(const StepPlanes& a, int z0, int z1);
void planes_avx512(const StepPlanes& a, int z0, int z1);  // only where avx512_supported()
bool avx512_supported();   // this build has the AVX-512 kernels and this CPU runs them

}  // namespace lattice_rows
}  // namespace slurry
