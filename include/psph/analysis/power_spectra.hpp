#pragma once
// Shell-averaged power spectra of the SPH velocity and density fields on an N^3 periodic grid
// (grid_deposition.hpp, slab_transform.hpp). With f^(k) = sum_g f_g e^{-i k.x_g} the
// unnormalised DFT of the node values and k0 = 2 pi / L, shell s holds the modes with
// round(|k| / k0) = s, and
//   E_V(s)   = 1/2 sum_{shell s} |v^(k)|^2 / N^6                (volume-weighted velocity v)
//   E_M(s)   = 1/2 sum_{shell s} |w^(k)|^2 / N^6,  w = p / sqrt(rho)   (mass-weighted)
//   P_rho(s) =     sum_{shell s} |rho^(k)|^2 / N^6               (density)
// so that (Parseval) sum_s E_V = <v^2>/2, sum_s E_M = <rho v^2>/2 and sum_s P_rho = <rho^2>,
// the means over the nodes; E(k) per unit wavenumber is E(s) / k0. Shell 0 holds the mean
// (k = 0). The mass-weighted form w = sqrt(rho) v is the one whose spectrum sums to the kinetic
// energy density (Kritsuk et al. 2007, ApJ 665, 416; compared with the volume-weighted one by
// Price & Federrath 2010, MNRAS 406, 1659).
#include <mpi.h>

#include <cstddef>
#include <vector>

#include "psph/core/box.hpp"
#include "psph/core/particles.hpp"
#include "psph/core/reductions.hpp"
#include "psph/kernels/kernel.hpp"

namespace psph {

struct PowerSpectra {
  int grid = 0;
  double box_size = 0.0;
  std::vector<double> k;                // mean |k| of the shell's modes (0 if none)
  std::vector<double> modes;            // number of modes of the whole k space in the shell
  std::vector<double> velocity_volume;  // E_V
  std::vector<double> velocity_mass;    // E_M
  std::vector<double> density;          // P_rho
  double mean_h = 0.0;                  // mean kernel support radius of the particles
};

// The spectra of the particles [0, owned) of every rank of comm on an n^3 grid (n >= 2, even).
// Collective over comm; `sums` must reduce over the same ranks (the Domain, or
// serial_reductions() for one). Every rank receives the whole result.
PowerSpectra power_spectra(const Particles& p, std::size_t owned, const Box& box,
                           KernelType kernel, int n, MPI_Comm comm, const Reductions& sums);

}  // namespace psph
